// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/param_conversion.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace avm::config {
namespace {

using sdk::ParamSpec;
using sdk::ParamValue;
using ::testing::ElementsAre;

// The value of `yaml` (the text after "v: ") under `spec`, or the problem lines.
struct Result {
  std::optional<ParamValue> value;
  std::vector<std::string> problems;
};

Result convert(const ParamSpec& spec, const std::string& yaml) {
  const DocNode root = parse_document("v: " + yaml, "f");
  Result r;
  std::vector<Problem> problems;
  r.value = convert_value(spec, root.at("v"), "k", &problems);
  for (const auto& p : problems) {
    r.problems.push_back(p.to_string());
  }
  return r;
}

TEST(ParamConversion, IntegersForIntegerParameters) {
  const ParamSpec spec = ParamSpec::Int("k", 1, "", "").range(1, 1000);
  EXPECT_EQ(convert(spec, "7").value->as_int(), 7);
  EXPECT_THAT(convert(spec, "abc").problems,
              ElementsAre("f:1:4: k: expected integer in [1, 1000], got \"abc\""));
  EXPECT_THAT(convert(spec, "2.0").problems,
              ElementsAre("f:1:4: k: expected integer in [1, 1000], got \"2.0\""));
  EXPECT_THAT(convert(spec, "\"7\"").problems,
              ElementsAre("f:1:4: k: expected integer in [1, 1000], got \"7\""));
  EXPECT_THAT(convert(spec, "0").problems,
              ElementsAre("f:1:4: k: expected integer in [1, 1000], got 0"));
  EXPECT_THAT(convert(spec, "[1]").problems,
              ElementsAre("f:1:4: k: expected integer in [1, 1000], got a list"));
}

TEST(ParamConversion, DoublesAcceptIntegersAndRejectNonFinite) {
  const ParamSpec spec = ParamSpec::Double("k", 1.0, "m", "");
  const Result two = convert(spec, "2");
  EXPECT_EQ(two.value->type(), AVM_PARAM_DOUBLE);
  EXPECT_EQ(two.value->as_double(), 2.0);
  EXPECT_EQ(convert(spec, "1e-3").value->as_double(), 1e-3);
  EXPECT_THAT(convert(spec, ".inf").problems,
              ElementsAre("f:1:4: k: expected double [m], got inf"));
  EXPECT_THAT(convert(spec, "").problems,
              ElementsAre("f:1:1: k: expected double [m], got nothing"));
}

TEST(ParamConversion, BoolsStringsEnumsAndPaths) {
  EXPECT_TRUE(convert(ParamSpec::Bool("k", false, ""), "true").value->as_bool());
  EXPECT_THAT(convert(ParamSpec::Bool("k", false, ""), "on").problems,
              ElementsAre("f:1:4: k: expected bool, got \"on\""));
  EXPECT_EQ(convert(ParamSpec::String("k", "", ""), "123").value->as_string(), "123");
  EXPECT_EQ(convert(ParamSpec::String("k", "x", ""), "").value->as_string(), "");
  EXPECT_THAT(convert(ParamSpec::String("k", "", ""), "{a: 1}").problems,
              ElementsAre("f:1:4: k: expected string, got a map"));
  const ParamSpec mode = ParamSpec::Enum("k", "a", {"a", "b"}, "");
  EXPECT_EQ(convert(mode, "b").value->type(), AVM_PARAM_ENUM);
  EXPECT_THAT(convert(mode, "c").problems,
              ElementsAre("f:1:4: k: expected enum {a, b}, got \"c\""));
  EXPECT_EQ(convert(ParamSpec::Path("k", "", ""), "a/b").value->type(), AVM_PARAM_PATH);
}

TEST(ParamConversion, ArraysTakeAFlatListOrRows) {
  const ParamSpec K = ParamSpec::Array("k", 3, 3, {}, "", "");
  const Result flat = convert(K, "[1, 0, 2, 0, 1, 3, 0, 0, 1]");
  EXPECT_EQ(flat.value->rows(), 3);
  EXPECT_EQ(flat.value->cols(), 3);
  EXPECT_EQ(flat.value->as_array()[5], 3.0);
  const Result rows = convert(K, "[[1, 0, 2], [0, 1, 3], [0, 0, 1]]");
  EXPECT_TRUE(same_value(*rows.value, *flat.value));
  EXPECT_THAT(convert(K, "[1, 2, 3, 4]").problems,
              ElementsAre("f:1:4: k: expected double array 3x3, got 1x4"));
  EXPECT_THAT(convert(K, "[[1, 2, 3], [1, 2], [1, x, 3]]").problems,
              ElementsAre("f:1:16: k[1]: expected a row of 3 values like row 0, got 2",
                          "f:1:28: k[2][1]: expected double, got \"x\""));
  EXPECT_THAT(convert(K, "5").problems,
              ElementsAre("f:1:4: k: expected double array 3x3, got \"5\""));
  const ParamSpec points = ParamSpec::Array("k", -1, 2, {}, "", "");
  const Result three = convert(points, "[1, 2, 3, 4, 5, 6]");
  EXPECT_EQ(three.value->rows(), 3);
  EXPECT_EQ(three.value->cols(), 2);
  const ParamSpec radii = ParamSpec::Array("k", 1, 4, {}, "m", "").range(0.05, 5.0);
  EXPECT_THAT(convert(radii, "[0.3, -0.3, 0.3, 0.3]").problems,
              ElementsAre("f:1:4: k: expected double array 1x4 in [0.05, 5] [m], got "
                          "[0.3, -0.3, 0.3, 0.3]"));
}

TEST(ParamConversion, StringLists) {
  const ParamSpec spec = ParamSpec::StringList("k", {}, "");
  EXPECT_EQ(convert(spec, "[a, 1, \"b\"]").value->as_string_list(),
            (std::vector<std::string>{"a", "1", "b"}));
  EXPECT_THAT(convert(spec, "a").problems,
              ElementsAre("f:1:4: k: expected string list, got \"a\""));
  EXPECT_THAT(convert(spec, "[a, [b]]").problems,
              ElementsAre("f:1:8: k[1]: expected string, got a list"));
}

TEST(ParamConversion, InfersTypesWithoutASpec) {
  const auto infer = [](const std::string& yaml) {
    std::vector<Problem> problems;
    return infer_value(parse_document("v: " + yaml, "f").at("v"), "k", &problems);
  };
  EXPECT_EQ(infer("true")->type(), AVM_PARAM_BOOL);
  EXPECT_EQ(infer("3")->type(), AVM_PARAM_INT64);
  EXPECT_EQ(infer("3.5")->type(), AVM_PARAM_DOUBLE);
  EXPECT_EQ(infer("x")->type(), AVM_PARAM_STRING);
  EXPECT_EQ(infer("\"3\"")->type(), AVM_PARAM_STRING);
  EXPECT_EQ(infer("[1, 2.5]")->type(), AVM_PARAM_DOUBLE_ARRAY);
  EXPECT_EQ(infer("[[1, 2], [3, 4]]")->rows(), 2);
  EXPECT_EQ(infer("[a, 2]")->type(), AVM_PARAM_STRING_LIST);
  EXPECT_EQ(infer("[]")->type(), AVM_PARAM_STRING_LIST);
  EXPECT_FALSE(infer("{a: 1}"));
}

TEST(ParamConversion, ComparesValuesAndSets) {
  EXPECT_TRUE(same_value(ParamValue::Double(1.0), ParamValue::Double(1.0)));
  EXPECT_FALSE(same_value(ParamValue::Double(1.0), ParamValue::Int(1)));
  EXPECT_FALSE(same_value(ParamValue::Array({1, 2}, 1, 2), ParamValue::Array({1, 2}, 2, 1)));
  EXPECT_FALSE(same_value(ParamValue::String("a"), ParamValue::Path("a")));
  sdk::ParamSet a, b;
  a.set("x", ParamValue::Int(1)).set("y", ParamValue::Bool(true));
  b.set("x", ParamValue::Int(1)).set("y", ParamValue::Bool(true));
  EXPECT_TRUE(same_params(a, b));
  b.set("y", ParamValue::Bool(false));
  EXPECT_FALSE(same_params(a, b));
}

}  // namespace
}  // namespace avm::config
