// check_param_value: declared types, inclusive ranges, choices, lists and maps; resolve_paths.
#include <gtest/gtest.h>

#include <limits>

#include "kinelab/host/param_checker.hpp"

namespace {

using kinelab::ParamSpec;
using kinelab::Value;
using kinelab::host::check_param_value;

std::string why(const ParamSpec& spec, const Value& v) { return check_param_value(spec, v).value_or("ok"); }

TEST(HostParamChecker, IntegerRangeIsInclusive) {
  const auto spec = ParamSpec::integer("frames", "Frames").unit("frames").range(1, 10);
  EXPECT_EQ(why(spec, Value(1)), "ok");
  EXPECT_EQ(why(spec, Value(10)), "ok");
  EXPECT_EQ(why(spec, Value(0)), "value 0 is out of range [1, 10] frames");
  EXPECT_EQ(why(spec, Value(11)), "value 11 is out of range [1, 10] frames");
  EXPECT_EQ(why(spec, Value(2.5)), "expected an integer, got number 2.5");
  EXPECT_EQ(why(spec, Value(3.0)), "expected an integer, got number 3.0");
  EXPECT_EQ(why(spec, Value("3")), "expected an integer, got string 3");
}

TEST(HostParamChecker, NumberHalfOpenRange) {
  const auto spec = ParamSpec::number("cutoff_hz", "Cutoff").unit("Hz").min(0.01);
  EXPECT_EQ(spec.range_text(), "[0.01, inf)");
  EXPECT_EQ(why(spec, Value(0.01)), "ok");
  EXPECT_EQ(why(spec, Value(6)), "ok");  // an integer is a number
  EXPECT_EQ(why(spec, Value(-3)), "value -3 is out of range [0.01, inf) Hz");
  EXPECT_EQ(why(spec, Value(std::numeric_limits<double>::quiet_NaN())), "expected a number, got NaN");
  EXPECT_EQ(why(spec, Value(true)), "expected a number, got boolean true");
  EXPECT_EQ(ParamSpec::number("x", "x").range_text(), "");
  EXPECT_EQ(ParamSpec::number("x", "x").max(5).range_text(), "(-inf, 5]");
}

TEST(HostParamChecker, BooleanStringChoicePath) {
  EXPECT_EQ(why(ParamSpec::boolean("b", "b"), Value(false)), "ok");
  EXPECT_EQ(why(ParamSpec::boolean("b", "b"), Value("yes")), "expected true or false, got yes");
  EXPECT_EQ(why(ParamSpec::string("s", "s"), Value(3)), "expected a string, got integer 3");
  const auto axis = ParamSpec::choice("axis", "Axis", {"x", "y", "z"});
  EXPECT_EQ(why(axis, Value("y")), "ok");
  EXPECT_EQ(why(axis, Value("w")), "'w' is not one of: x, y, z");
  EXPECT_EQ(why(ParamSpec::path("file", "f"), Value("")), "expected a file path, got an empty string");
  EXPECT_EQ(why(ParamSpec::path("file", "f"), Value("a.csv")), "ok");
}

TEST(HostParamChecker, ListsAndMapsCheckEveryItem) {
  const auto list = ParamSpec::number_list("weights", "w").range(0, 1);
  EXPECT_EQ(why(list, Value(Value::List{0.5, 1})), "ok");
  EXPECT_EQ(why(list, Value(Value::List{0.5, 5})), "item 1: value 5 is out of range [0, 1]");
  EXPECT_EQ(why(list, Value(0.5)), "expected a list, got number 0.5");
  EXPECT_EQ(why(ParamSpec::string_list("l", "l"), Value(Value::List{"a", 2})), "item 1: expected a string, got integer 2");
  const auto map = ParamSpec::number_map("offset", "o").min(0);
  EXPECT_EQ(why(map, Value(Value::Map{{"left", Value(2)}, {"right", Value(-1)}})),
            "entry 'right': value -1 is out of range [0, inf)");
  EXPECT_EQ(why(map, Value(Value::List{1})), "expected a map (name: value), got list [1]");
  EXPECT_EQ(why(ParamSpec::path_map("files", "f"), Value(Value::Map{{"left", Value("")}})),
            "entry 'left': expected a file path, got an empty string");
  EXPECT_EQ(why(ParamSpec::any("x", "x"), Value(Value::List{1, "a"})), "ok");
}

TEST(HostParamChecker, DescribeParam) {
  EXPECT_EQ(kinelab::host::describe_param(ParamSpec::number("cutoff_hz", "c").unit("Hz").min(0.01).def(6.0)),
            "number, Hz, in [0.01, inf), default 6.0");
  EXPECT_EQ(kinelab::host::describe_param(ParamSpec::string("landmark", "l").required()), "string, required");
  EXPECT_EQ(kinelab::host::describe_param(ParamSpec::choice("axis", "a", {"x", "y"}).def("x")),
            "choice: x | y, default x");
}

TEST(HostParamChecker, ResolvePathsAgainstTheConfigFolder) {
  const std::filesystem::path base = "/data/project/configs";
  const Value rel = kinelab::host::resolve_paths(ParamSpec::path("file", "f"), Value("../raw/left.csv"), base);
  EXPECT_EQ(rel.as_string(), "/data/project/raw/left.csv");
  const Value abs = kinelab::host::resolve_paths(ParamSpec::path("file", "f"), Value("/x/y.csv"), base);
  EXPECT_EQ(abs.as_string(), "/x/y.csv");
  const Value map = kinelab::host::resolve_paths(ParamSpec::path_map("files", "f"),
                                                 Value(Value::Map{{"left", Value("l.csv")}}), base);
  EXPECT_EQ(map.find("left")->as_string(), "/data/project/configs/l.csv");
  // Other types are not touched.
  EXPECT_EQ(kinelab::host::resolve_paths(ParamSpec::string("s", "s"), Value("a/b"), base).as_string(), "a/b");
}

}  // namespace
