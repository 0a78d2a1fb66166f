// YAML scalar typing (YAML 1.2 core schema; quoted scalars are strings) and locations.
#include <gtest/gtest.h>

#include <cmath>

#include "kinelab/host/config_error.hpp"
#include "kinelab/host/yaml_value.hpp"

namespace {

using kinelab::Value;
using kinelab::host::parse_yaml;

const Value& at(const Value& map, const std::string& key) {
  const Value* v = map.find(key);
  if (!v) throw std::runtime_error("no key " + key);
  return *v;
}

TEST(HostYamlValue, ScalarTyping) {
  const Value v = parse_yaml(
      "quoted: \"3\"\nsingle: '3'\ninteger: 3\nnegative: -12\nplus: +5\nnumber: 3.0\nexponent: 1e3\n"
      "leading_dot: .5\ninf: .inf\nminus_inf: -.inf\nnan: .nan\nnull_word: null\ntilde: ~\nempty:\n"
      "yes_true: true\nno_false: False\nquoted_true: \"true\"\nword: abc\nquoted_null: 'null'\n",
      "t.yaml");
  EXPECT_TRUE(at(v, "quoted").is_string());
  EXPECT_EQ(at(v, "quoted").as_string(), "3");
  EXPECT_TRUE(at(v, "single").is_string());
  EXPECT_EQ(at(v, "integer").type(), Value::Type::integer);
  EXPECT_EQ(at(v, "integer").as_integer(), 3);
  EXPECT_EQ(at(v, "negative").as_integer(), -12);
  EXPECT_EQ(at(v, "plus").as_integer(), 5);
  EXPECT_EQ(at(v, "number").type(), Value::Type::number);
  EXPECT_EQ(at(v, "number").as_number(), 3.0);
  EXPECT_EQ(at(v, "exponent").type(), Value::Type::number);
  EXPECT_EQ(at(v, "exponent").as_number(), 1000.0);
  EXPECT_EQ(at(v, "leading_dot").as_number(), 0.5);
  EXPECT_EQ(at(v, "inf").type(), Value::Type::number);
  EXPECT_TRUE(std::isinf(at(v, "inf").as_number()) && at(v, "inf").as_number() > 0);
  EXPECT_TRUE(std::isinf(at(v, "minus_inf").as_number()) && at(v, "minus_inf").as_number() < 0);
  EXPECT_TRUE(std::isnan(at(v, "nan").as_number()));
  EXPECT_TRUE(at(v, "null_word").is_null());
  EXPECT_TRUE(at(v, "tilde").is_null());
  EXPECT_TRUE(at(v, "empty").is_null());
  EXPECT_EQ(at(v, "yes_true").type(), Value::Type::boolean);
  EXPECT_TRUE(at(v, "yes_true").as_bool());
  EXPECT_FALSE(at(v, "no_false").as_bool());
  EXPECT_TRUE(at(v, "quoted_true").is_string());
  EXPECT_EQ(at(v, "word").as_string(), "abc");
  EXPECT_TRUE(at(v, "quoted_null").is_string());
}

TEST(HostYamlValue, ListsAndMapsKeepOrderAndLocations) {
  const Value v = parse_yaml("top:\n  b: [1, two, 3.5]\n  a:\n    - x\n    - {k: v}\n", "t.yaml");
  const auto& top = at(v, "top");
  ASSERT_TRUE(top.is_map());
  ASSERT_EQ(top.as_map().size(), 2u);
  EXPECT_EQ(top.as_map()[0].first, "b");  // file order, not sorted
  EXPECT_EQ(top.as_map()[1].first, "a");
  const auto& b = at(top, "b");
  ASSERT_TRUE(b.is_list());
  EXPECT_TRUE(b.as_list()[0].is_integer());
  EXPECT_TRUE(b.as_list()[1].is_string());
  EXPECT_TRUE(b.as_list()[2].is_number());
  // "  b: [1, two, 3.5]": the list starts at column 6, "two" at column 10 of line 2.
  EXPECT_EQ(b.line, 2);
  EXPECT_EQ(b.column, 6);
  EXPECT_EQ(b.key_line, 2);
  EXPECT_EQ(b.key_column, 3);
  EXPECT_EQ(b.as_list()[1].line, 2);
  EXPECT_EQ(b.as_list()[1].column, 10);
  const auto& k = at(at(top, "a").as_list()[1], "k");
  EXPECT_EQ(k.line, 5);
  EXPECT_EQ(k.column, 11);  // "    - {k: v}"
}

TEST(HostYamlValue, DuplicateKeyIsAnErrorAtTheSecondKey) {
  try {
    parse_yaml("a: 1\nb: 2\na: 3\n", "dup.yaml");
    FAIL() << "no error";
  } catch (const kinelab::host::ConfigError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].text(), "dup.yaml:3:1: error: duplicate key 'a' (first at line 1)");
  }
}

TEST(HostYamlValue, SyntaxErrorNamesFileLineAndColumn) {
  try {
    parse_yaml("a: [1, 2\nb: 3\n", "bad.yaml");
    FAIL() << "no error";
  } catch (const kinelab::host::ConfigError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    const auto& d = e.diagnostics()[0];
    EXPECT_EQ(d.where.file, "bad.yaml");
    EXPECT_GE(d.where.line, 1);
    EXPECT_GE(d.where.column, 1);
    EXPECT_EQ(d.message.rfind("YAML syntax: ", 0), 0u) << d.message;
  }
}

TEST(HostYamlValue, CommandLineScalars) {
  using kinelab::host::parse_yaml_scalar;
  EXPECT_EQ(parse_yaml_scalar("3", "--set a.b").type(), Value::Type::integer);
  EXPECT_EQ(parse_yaml_scalar("3.5", "--set a.b").type(), Value::Type::number);
  EXPECT_EQ(parse_yaml_scalar("\"3\"", "--set a.b").type(), Value::Type::string);
  EXPECT_EQ(parse_yaml_scalar("abc", "--set a.b").as_string(), "abc");
  EXPECT_TRUE(parse_yaml_scalar("true", "--set a.b").as_bool());
  const Value list = parse_yaml_scalar("[1, 2]", "--set a.b");
  ASSERT_TRUE(list.is_list());
  EXPECT_EQ(list.as_list().size(), 2u);
  EXPECT_EQ(list.line, 0);  // not from a file
  try {
    parse_yaml_scalar("[1, 2", "--set a.b");
    FAIL() << "no error";
  } catch (const kinelab::host::ConfigError& e) {
    EXPECT_EQ(e.diagnostics()[0].where.origin, "--set a.b");
    EXPECT_EQ(e.diagnostics()[0].text().rfind("--set a.b: error: cannot parse value '[1, 2': ", 0), 0u)
        << e.diagnostics()[0].text();
  }
}

}  // namespace
