// The report's parts, each against values worked out by hand: event times, series values
// between samples, the findings' verdicts, the JSON reader, base64 (RFC 4648's vectors),
// the decimals a unit gets.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include <kinelab/error.hpp>
#include <kinelab/json.hpp>

#include "base64.hpp"
#include "event_times.hpp"
#include "findings.hpp"
#include "number_format.hpp"
#include "series_lookup.hpp"

namespace {

using namespace kinelab_report;

std::shared_ptr<const kinelab::EventList> events(std::vector<kinelab::Event> e) {
  auto list = std::make_shared<kinelab::EventList>();
  list->events = std::move(e);
  return list;
}

EventTimes two_feet() {
  // Not in time order on purpose: #k counts in time order.
  return EventTimes({events({{"takeoff", 0.30, ""}, {"touchdown", 0.20, ""}, {"touchdown", 0.86, ""}}),
                     events({{"touchdown", 0.66, ""}, {"touchdown", -0.02, ""}, {"takeoff", 0.08, ""}})},
                    {"left", "right"});
}

// The DataError message of resolving `when` at `where`, or "(resolved)".
std::string resolve_error(const EventTimes& e, const char* when, const std::string& where) {
  try {
    e.resolve(kinelab::Value(when), where);
  } catch (const kinelab::DataError& x) {
    return x.what();
  }
  return "(resolved)";
}

// A series on 100 Hz from t = -0.1 s: value = 10 t + 1 (so linear interpolation is exact).
std::shared_ptr<const kinelab::SeriesSet> linear_series() {
  auto s = std::make_shared<kinelab::SeriesSet>();
  s->fps = 100;
  s->t0_s = -0.1;
  s->series = {{"line", "deg", "10 t + 1"}};
  s->values.resize(121, 1);
  for (int f = 0; f < 121; ++f) s->values(f, 0) = 10.0 * s->time_s(f) + 1.0;
  return s;
}

TEST(ReportEventTimes, NamesLabelsOccurrencesAndOffsets) {
  const EventTimes e = two_feet();
  EXPECT_DOUBLE_EQ(e.resolve(kinelab::Value(0.5), "x"), 0.5);
  EXPECT_DOUBLE_EQ(e.resolve(kinelab::Value("takeoff"), "x"), 0.30);  // the first list that has one
  EXPECT_DOUBLE_EQ(e.resolve(kinelab::Value("right:takeoff"), "x"), 0.08);
  EXPECT_DOUBLE_EQ(e.resolve(kinelab::Value("right:touchdown#2"), "x"), 0.66);  // time order, not list order
  EXPECT_DOUBLE_EQ(e.resolve(kinelab::Value("left:takeoff+0.4"), "x"), 0.30 + 0.4);
  EXPECT_DOUBLE_EQ(e.resolve(kinelab::Value("right:touchdown#2-0.05"), "x"), 0.66 - 0.05);
  EXPECT_DOUBLE_EQ(e.resolve(kinelab::Value("touchdown#2"), "x"), 0.86);  // the left list has two
}

// The SDK's before/after references (kinelab/math/event_reference.hpp): with a label in that
// list; without one over both lists merged in time order, so the feet's events can be tied.
TEST(ReportEventTimes, BeforeAndAfterReferences) {
  const EventTimes e = two_feet();
  EXPECT_DOUBLE_EQ(e.resolve(kinelab::Value("right:touchdown after takeoff"), "x"), 0.66);
  EXPECT_DOUBLE_EQ(e.resolve(kinelab::Value("left:touchdown before takeoff-0.01"), "x"), 0.20 - 0.01);
  // Merged: the first takeoff is the right foot's (0.08 s), the touchdown after it the left's.
  EXPECT_DOUBLE_EQ(e.resolve(kinelab::Value("touchdown after takeoff"), "x"), 0.20);
  EXPECT_DOUBLE_EQ(e.resolve(kinelab::Value("touchdown after takeoff#2+0.1"), "x"), 0.66 + 0.1);  // after 0.30 s
  // The left list has one takeoff.
  const std::string none = resolve_error(e, "left:touchdown after takeoff#2", "findings[0].at");
  EXPECT_NE(none.find("findings[0].at: no event 'left:touchdown after takeoff#2'; the events inputs have: "
                      "left:touchdown#1, left:takeoff#1, left:touchdown#2"),
            std::string::npos)
      << none;
  const std::string malformed = resolve_error(e, "touchdown after", "at");
  EXPECT_NE(malformed.find("at: event reference 'touchdown after': an event name is missing"), std::string::npos)
      << malformed;
}

TEST(ReportEventTimes, ErrorsNameTheParameterAndWhatThereIs) {
  const EventTimes e = two_feet();
  const std::string label = resolve_error(e, "rigth:touchdown", "findings[2].to");
  EXPECT_NE(label.find("findings[2].to: no events input labelled 'rigth' (did you mean 'right'?)"), std::string::npos)
      << label;
  const std::string third = resolve_error(e, "right:touchdown#3", "at");
  EXPECT_NE(third.find("right:touchdown#2"), std::string::npos) << third;  // the list of events
  EXPECT_THROW(e.resolve(kinelab::Value("takeoff#0"), "at"), kinelab::DataError);
  EXPECT_THROW(e.resolve(kinelab::Value("takeoff+x"), "at"), kinelab::DataError);
  EXPECT_THROW(e.resolve(kinelab::Value(true), "at"), kinelab::DataError);
}

TEST(ReportSeries, ValueBetweenSamplesIsLinearAndNaNOutside) {
  const SeriesLookup lookup({linear_series()});
  const SeriesRef s = lookup.find("line", "x");
  EXPECT_NEAR(value_at(s, 0.123), 10 * 0.123 + 1, 1e-12);  // between samples
  EXPECT_NEAR(value_at(s, -0.1), 0.0, 1e-12);              // the first sample
  EXPECT_NEAR(value_at(s, 1.1), 12.0, 1e-12);              // the last
  EXPECT_TRUE(std::isnan(value_at(s, 1.2)));
  EXPECT_NEAR(range_in(s, 0.0, 0.5), 5.0, 1e-12);
  EXPECT_THROW(lookup.find("lien", "findings[1].series"), kinelab::DataError);
}

TEST(ReportFindings, VerdictsFollowTheToleranceAndTheDirection) {
  const SeriesLookup lookup({linear_series()});
  const EventTimes e = two_feet();
  // At left:takeoff (0.30 s) the line is 4.0 deg.
  const auto specs = read_findings(kinelab::Value(kinelab::Value::List{
      kinelab::Value::Map{{"statement", "at 4 within 0.5"}, {"series", "line"}, {"at", "left:takeoff"},
                          {"expected", 4.4}, {"tolerance", 0.5}},
      kinelab::Value::Map{{"statement", "at 4 within 0.3"}, {"series", "line"}, {"at", "left:takeoff"},
                          {"expected", 4.4}, {"tolerance", 0.3}},
      kinelab::Value::Map{{"statement", "rises"}, {"check", "rises"}, {"series", "line"}, {"from", 0.1}, {"to", 0.2}},
      kinelab::Value::Map{{"statement", "rises by 2"}, {"check", "rises"}, {"series", "line"}, {"from", 0.1},
                          {"to", 0.2}, {"expected", 2.0}},
  }));
  const auto r = check_findings(specs, lookup, e);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_TRUE(r[0].holds);
  EXPECT_FALSE(r[1].holds);
  EXPECT_EQ(r[0].measured, "4.0°");  // deg: one decimal
  EXPECT_TRUE(r[2].holds);
  EXPECT_FALSE(r[3].holds);  // it rises by 1.0 only
  EXPECT_EQ(r[2].measured, "2.0° → 3.0°");
}

TEST(ReportFindings, MinimumChecksTheValueAndWhenItComes) {
  // |t − 0.5| × 100 + 40: smallest, 40°, at 0.5 s.
  auto s = std::make_shared<kinelab::SeriesSet>();
  s->fps = 100;
  s->series = {{"v", "deg", ""}};
  s->values.resize(101, 1);
  for (int f = 0; f <= 100; ++f) s->values(f, 0) = std::abs(f / 100.0 - 0.5) * 100.0 + 40.0;
  const SeriesLookup lookup({s});
  const EventTimes e = two_feet();  // left:takeoff at 0.30 s
  auto spec = [](double expected, double at_offset, double time_tolerance) {
    return kinelab::Value::Map{{"statement", "s"}, {"check", "minimum"}, {"series", "v"}, {"from", 0.0}, {"to", 1.0},
                               {"expected", expected}, {"tolerance", 5}, {"at", "left:takeoff+" + std::to_string(at_offset)},
                               {"time_tolerance", time_tolerance}};
  };
  const auto specs = read_findings(kinelab::Value(kinelab::Value::List{
      spec(45, 0.25, 0.1),    // 40 within 5 of 45, at 0.5 within 0.1 of 0.55: holds
      spec(50, 0.25, 0.1),    // 40 is 10 off
      spec(45, 0.4, 0.05)}));  // at 0.5, 0.2 from 0.7
  const auto r = check_findings(specs, lookup, e);
  EXPECT_TRUE(r[0].holds);
  EXPECT_EQ(r[0].measured, "40.0° at 0.500 s (0.50 s after 0 s)");
  EXPECT_FALSE(r[1].holds);
  EXPECT_FALSE(r[2].holds);
}

TEST(ReportFindings, VariesMostComparesTheRateOfChangeInsideAndOutside) {
  // A step of 5 at t = 0.5 s, elsewhere steps of 0.1 (10 deg/s): 35 deg/s in [0.4, 0.6] against
  // 10 outside; in [0.6, 0.9] 10 against more than 10.
  auto s = std::make_shared<kinelab::SeriesSet>();
  s->fps = 100;
  s->series = {{"a", "deg", ""}};
  s->values.resize(100, 1);
  for (int f = 0; f < 100; ++f) s->values(f, 0) = 0.1 * f + (f >= 50 ? 5.0 : 0.0);
  const SeriesLookup lookup({s});
  const EventTimes e({}, {});
  const auto inside = read_findings(kinelab::Value(kinelab::Value::List{kinelab::Value::Map{
      {"statement", "s"}, {"check", "varies_most"}, {"series", kinelab::Value::List{"a"}}, {"from", 0.4}, {"to", 0.6}}}));
  EXPECT_TRUE(check_findings(inside, lookup, e)[0].holds);
  const auto outside = read_findings(kinelab::Value(kinelab::Value::List{kinelab::Value::Map{
      {"statement", "s"}, {"check", "varies_most"}, {"series", "a"}, {"from", 0.6}, {"to", 0.9}}}));
  EXPECT_FALSE(check_findings(outside, lookup, e)[0].holds);
}

TEST(ReportFindings, ShapeErrorsNameTheEntry) {
  auto message = [](kinelab::Value::Map m) {
    try {
      read_findings(kinelab::Value(kinelab::Value::List{kinelab::Value(std::move(m))}));
    } catch (const kinelab::ParamError& e) {
      EXPECT_EQ(e.param(), "findings");
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({{"statement", "s"}, {"series", "a"}, {"at", 0.1}, {"expected", 1}}),
            "findings[1]: 'tolerance' is required for this check");
  EXPECT_EQ(message({{"statement", "s"}, {"series", "a"}, {"at", 0.1}, {"expected", 1}, {"tolerence", 1}}),
            "findings[1]: unknown key 'tolerence' (did you mean 'tolerance'?)");
  EXPECT_EQ(message({{"series", "a"}}), "findings[1]: 'statement' (the text of the finding) is required");
  EXPECT_EQ(message({{"statement", "s"}, {"check", "falls"}, {"series", "a"}}),
            "findings[1].check: expected value, minimum, rises or varies_most, got falls");
}

TEST(ReportJson, ReadsWhatSyncJsonHolds) {
  const auto v = kinelab::parse_json(
      R"({"method": "a \"b\" \u00e9 \ud83d\ude00", "cameras": [{"camera": "left", "reference": true, "offset_frames": 0},
          {"camera": "right", "offset_frames": 0.379, "uncertainty_frames": 1.5e-3, "curve": [[1, null]]}]})",
      "sync.json");
  EXPECT_EQ(v.find("method")->as_string(), "a \"b\" \xC3\xA9 \xF0\x9F\x98\x80");
  const auto& cams = v.find("cameras")->as_list();
  ASSERT_EQ(cams.size(), 2u);
  EXPECT_TRUE(cams[0].find("reference")->as_bool());
  EXPECT_TRUE(cams[0].find("offset_frames")->is_integer());
  EXPECT_DOUBLE_EQ(cams[1].find("offset_frames")->as_number(), 0.379);
  EXPECT_DOUBLE_EQ(cams[1].find("uncertainty_frames")->as_number(), 0.0015);
  EXPECT_TRUE(cams[1].find("curve")->as_list()[0].as_list()[1].is_null());
}

TEST(ReportJson, MalformedTextIsAnErrorWithItsLine) {
  for (const char* bad : {"{\"a\": 1,\n\"b\" 2}", "[1, 2", "{\"a\": tru}", "\"\\x\"", "[01x]", "{} {}"}) {
    try {
      kinelab::parse_json(bad, "sync.json");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const kinelab::DataError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("sync.json:", 0), 0u) << e.what();
    }
  }
  try {
    kinelab::parse_json("{\"a\": 1,\n\"b\" 2}", "sync.json");
  } catch (const kinelab::DataError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("sync.json:2: ", 0), 0u) << e.what();
  }
  EXPECT_THROW(kinelab::parse_json(std::string(300, '[') + std::string(300, ']'), "deep.json"), kinelab::DataError);  // deeper than 256
}

TEST(ReportBase64, Rfc4648Vectors) {
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64_encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64_encode(std::string("\xff\x00\xfe", 3)), "/wD+");
}

TEST(ReportNumbers, DecimalsSuitTheUnit) {
  EXPECT_EQ(format_with_unit(2.1049, "m"), "2.10 m");
  EXPECT_EQ(format_with_unit(0.1, "s"), "0.100 s");
  EXPECT_EQ(format_with_unit(159.96, "deg"), "160.0°");
  EXPECT_EQ(format_with_unit(8.049, "m/s"), "8.05 m/s");
  EXPECT_EQ(format_with_unit(std::nan(""), "m"), "n/a");
  EXPECT_EQ(format_with_unit(2.1049, "m", {{"m", 3}}), "2.105 m");
}

}  // namespace
