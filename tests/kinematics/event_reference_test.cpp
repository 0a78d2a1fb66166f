// Event references: the grammar and which event each form names.
#include <gtest/gtest.h>

#include <kinelab/error.hpp>
#include <kinelab/math/event_reference.hpp>

namespace km = kinelab::math;

namespace {

// Two feet over a hurdle: the sample's events (data/hurdling/README.md).
std::vector<kinelab::Event> sample_events() {
  kinelab::EventList left{{{"touchdown", 0.20, ""}, {"takeoff", 0.30, ""}, {"touchdown", 0.86, ""}, {"takeoff", 0.96, ""}}, {}};
  kinelab::EventList right{{{"right_touchdown", -0.02, ""}, {"right_takeoff", 0.08, ""}, {"right_touchdown", 0.66, ""},
                            {"right_takeoff", 0.74, ""}},
                           {}};
  return km::merged_events({&left, &right});
}

double time_of(const std::string& ref) {
  const auto e = km::resolve_event(km::parse_event_reference(ref), sample_events());
  return e ? e->time_s : -99;
}

}  // namespace

TEST(EventReference, MergedEventsAreInTimeOrder) {
  const auto events = sample_events();
  ASSERT_EQ(events.size(), 8u);
  for (std::size_t i = 1; i < events.size(); ++i) EXPECT_LE(events[i - 1].time_s, events[i].time_s);
  EXPECT_EQ(km::event_names(events),
            (std::vector<std::string>{"right_touchdown", "right_takeoff", "touchdown", "takeoff"}));
}

TEST(EventReference, EachFormNamesTheRightEvent) {
  EXPECT_DOUBLE_EQ(time_of("takeoff"), 0.30);
  EXPECT_DOUBLE_EQ(time_of("takeoff#2"), 0.96);
  EXPECT_DOUBLE_EQ(time_of("touchdown before takeoff"), 0.20);
  EXPECT_DOUBLE_EQ(time_of("right_touchdown after takeoff"), 0.66);
  EXPECT_DOUBLE_EQ(time_of("right_takeoff after right_touchdown after takeoff"), 0.74);
  EXPECT_DOUBLE_EQ(time_of("right_touchdown before takeoff"), -0.02);  // the last one before
  EXPECT_DOUBLE_EQ(time_of("takeoff after touchdown after takeoff"), 0.96);
  EXPECT_DOUBLE_EQ(time_of("touchdown after takeoff#2"), -99);  // none after 0.96
  EXPECT_DOUBLE_EQ(time_of("takeoff#3"), -99);
  EXPECT_DOUBLE_EQ(time_of("landing"), -99);
  EXPECT_DOUBLE_EQ(time_of("  touchdown   before\ttakeoff "), 0.20);  // any spacing
}

TEST(EventReference, TextIsTheNormalisedReference) {
  EXPECT_EQ(km::parse_event_reference("takeoff").text(), "takeoff");
  EXPECT_EQ(km::parse_event_reference("takeoff#2").text(), "takeoff#2");
  EXPECT_EQ(km::parse_event_reference(" a  after b#2 ").text(), "a after b#2");
  const auto ref = km::parse_event_reference("touchdown before takeoff");
  EXPECT_EQ(km::found_text(ref, {"touchdown", 0.2, ""}), "touchdown before takeoff (0.200 s)");
}

TEST(EventReference, RefusesWhatDoesNotParse) {
  for (const char* bad : {"", "   ", "before takeoff", "touchdown before", "takeoff#0", "takeoff#x", "#2",
                          "touchdown near takeoff", "a#2 after b"})
    EXPECT_THROW(km::parse_event_reference(bad), kinelab::Error) << "'" << bad << "'";
  try {
    km::event_reference_param(kinelab::Value("touchdown before"), "phases", "flight_time_s");
    ADD_FAILURE();
  } catch (const kinelab::ParamError& e) {
    EXPECT_EQ(e.param(), "phases");
    EXPECT_EQ(e.key(), "flight_time_s");
  }
  EXPECT_THROW(km::event_reference_param(kinelab::Value(3.0), "values", "x"), kinelab::ParamError);
}

// Event times: [label:]<reference>[±seconds], the grammar render.*, metric and report
// plugins share (kinelab/math/event_reference.hpp).
TEST(EventTime, LabelReferenceAndOffsetAreReadApart) {
  const auto t = km::parse_event_time("right:touchdown#2-0.05");
  EXPECT_EQ(t.label, "right");
  EXPECT_EQ(t.reference.text(), "touchdown#2");
  EXPECT_DOUBLE_EQ(t.offset_s, -0.05);
  EXPECT_EQ(t.text(), "right:touchdown#2-0.05");

  const auto chain = km::parse_event_time(" touchdown before takeoff +0.4 ");
  EXPECT_EQ(chain.label, "");
  EXPECT_EQ(chain.reference.text(), "touchdown before takeoff");
  EXPECT_DOUBLE_EQ(chain.offset_s, 0.4);
  EXPECT_EQ(chain.text(), "touchdown before takeoff+0.4");

  EXPECT_EQ(km::parse_event_time("takeoff").text(), "takeoff");
  EXPECT_DOUBLE_EQ(km::parse_event_time("takeoff+1e-3").offset_s, 0.001);
  // A '+' or '-' not followed by a whole finite number belongs to the name.
  EXPECT_EQ(km::parse_event_time("toe-off").reference.name, "toe-off");
  EXPECT_EQ(km::parse_event_time("toe-off-0.1").reference.name, "toe-off");
  EXPECT_DOUBLE_EQ(km::parse_event_time("toe-off-0.1").offset_s, -0.1);
  EXPECT_EQ(km::parse_event_time("takeoff-0.2x").reference.name, "takeoff-0.2x");
  EXPECT_EQ(km::parse_event_time("takeoff-inf").reference.name, "takeoff-inf");
  EXPECT_EQ(km::parse_event_time("-0.2").reference.name, "-0.2");  // a sign at the start is no offset
}

TEST(EventTime, ResolvesTheReferencePlusTheOffset) {
  const auto events = sample_events();
  auto at = [&](const std::string& text) { return km::resolve_event_time(km::parse_event_time(text), events); };
  EXPECT_DOUBLE_EQ(*at("takeoff+0.4"), 0.30 + 0.4);
  EXPECT_DOUBLE_EQ(*at("takeoff#2-0.1"), 0.96 - 0.1);
  EXPECT_DOUBLE_EQ(*at("right_touchdown after takeoff-0.05"), 0.66 - 0.05);
  EXPECT_DOUBLE_EQ(*at("left:takeoff"), 0.30);  // the label is the caller's to apply
  EXPECT_FALSE(at("takeoff#3+0.1").has_value());
  EXPECT_FALSE(at("landing").has_value());
}

TEST(EventTime, RefusesWhatDoesNotParse) {
  for (const char* bad : {"", "  ", "right:", ":takeoff", "a b:takeoff", "takeoff#0+0.1", "touchdown before-0.1",
                          "right:before takeoff"})
    EXPECT_THROW(km::parse_event_time(bad), kinelab::Error) << "'" << bad << "'";
  try {
    km::parse_event_time("takeoff#x+0.4");
    ADD_FAILURE();
  } catch (const kinelab::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'takeoff#x+0.4'"), std::string::npos) << e.what();  // the whole text
  }
}
