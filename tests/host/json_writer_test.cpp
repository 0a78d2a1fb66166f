// JsonWriter: escaping (checked by Python's json parser as an independent reader) and layout.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "host_test_helpers.hpp"
#include "kinelab/host/json_writer.hpp"

namespace {

using kinelab::host::JsonWriter;

TEST(HostJsonWriter, QuoteEscapes) {
  EXPECT_EQ(JsonWriter::quote("plain"), "\"plain\"");
  EXPECT_EQ(JsonWriter::quote("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(JsonWriter::quote("l1\nl2\r\t"), "\"l1\\nl2\\r\\t\"");
  EXPECT_EQ(JsonWriter::quote(std::string("\x01\x1f", 2)), "\"\\u0001\\u001f\"");
  EXPECT_EQ(JsonWriter::quote(std::string(1, '\0')), "\"\\u0000\"");
  EXPECT_EQ(JsonWriter::quote("\xc3\xa9t\xc3\xa9 \xe2\x86\x92"), "\"\xc3\xa9t\xc3\xa9 \xe2\x86\x92\"");  // UTF-8 passes through
}

// Bytes that are not UTF-8 would make run.json invalid JSON (RFC 8259 requires UTF-8): each
// becomes U+FFFD, and the well-formed text around it is kept.
TEST(HostJsonWriter, BytesThatAreNotUtf8BecomeReplacementCharacters) {
  EXPECT_EQ(JsonWriter::quote("caf\xe9 ok"), "\"caf\\ufffd ok\"");        // Latin-1 e-acute
  EXPECT_EQ(JsonWriter::quote("\xe2\x86"), "\"\\ufffd\\ufffd\"");        // a cut 3-byte sequence
  EXPECT_EQ(JsonWriter::quote("\xc3\xa9\xff\xc3\xa9"), "\"\xc3\xa9\\ufffd\xc3\xa9\"");  // valid around it
  EXPECT_EQ(JsonWriter::quote("\xed\xa0\x80"), "\"\\ufffd\\ufffd\\ufffd\"");  // a UTF-16 surrogate
}

TEST(HostJsonWriter, EveryControlCharacterRoundTripsThroughPython) {
  std::string nasty;
  for (int c = 0; c < 0x20; ++c) nasty += static_cast<char>(c);
  nasty += "\"\\/ end \xc3\xa9";
  JsonWriter j;
  j.begin_object();
  j.key("k\"ey\n");
  j.value(nasty);
  j.end_object();
  const auto flat = kinelab::test::host::flatten_json_text(j.str());
  ASSERT_EQ(flat.count("k\"ey\n"), 1u) << j.str();
  EXPECT_EQ(flat.at("k\"ey\n"), nasty);
}

TEST(HostJsonWriter, NestedLayout) {
  JsonWriter j;
  j.begin_object();
  j.key("a");
  j.value(1);
  j.key("b");
  j.begin_array();
  j.value("x");
  j.value(true);
  j.null();
  j.value(0.25);
  j.end_array();
  j.key("c");
  j.begin_object();
  j.end_object();
  j.key("d");
  j.begin_array();
  j.end_array();
  j.end_object();
  EXPECT_EQ(j.str(),
            "{\n"
            "  \"a\": 1,\n"
            "  \"b\": [\n"
            "    \"x\",\n"
            "    true,\n"
            "    null,\n"
            "    0.25\n"
            "  ],\n"
            "  \"c\": {},\n"
            "  \"d\": []\n"
            "}\n");
}

TEST(HostJsonWriter, NonFiniteNumbersBecomeNullAndDoublesRoundTrip) {
  JsonWriter j;
  j.begin_array();
  j.value(std::numeric_limits<double>::quiet_NaN());
  j.value(std::numeric_limits<double>::infinity());
  j.value(0.1 + 0.2);
  j.value(static_cast<std::int64_t>(-9007199254740993));
  j.end_array();
  const auto flat = kinelab::test::host::flatten_json_text(j.str());
  EXPECT_EQ(flat.at("0"), "null");
  EXPECT_EQ(flat.at("1"), "null");
  EXPECT_EQ(flat.at("2"), "0.30000000000000004");  // shortest round-trip form, as Python's repr
  EXPECT_EQ(flat.at("3"), "-9007199254740993");
}

}  // namespace
