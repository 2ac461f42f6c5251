// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "avm/sdk/params.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace avm::sdk {
namespace {

using ::testing::ElementsAre;

std::vector<ParamSpec> schema() {
  return {ParamSpec::Double("max_distance", 0.5, "m", "gate").range(0.0, 5.0),
          ParamSpec::Int("max_iter", 30, "", "iterations").range(1, 1000),
          ParamSpec::Enum("mode", "point_to_point", {"point_to_point", "point_to_line"}, "cost"),
          ParamSpec::Array("K", 3, 3, {1, 0, 0, 0, 1, 0, 0, 0, 1}, "", "camera matrix"),
          ParamSpec::Array("weights", -1, 2, {1, 2, 3, 4}, "", "pairs"),
          ParamSpec::StringList("classes", {"lane", "slot"}, "classes used"),
          ParamSpec::Bool("verbose", false, "log more")};
}

TEST(Params, ValidSetHasNoProblems) {
  ParamSet set;
  set.set("max_distance", ParamValue::Int(2));  // an integer where a double is declared
  set.set("mode", ParamValue::Enum("point_to_line"));
  set.set("K", ParamValue::Array({2, 0, 1, 0, 2, 1, 0, 0, 1}, 3, 3));
  set.set("weights", ParamValue::Array({1, 2}, 1, 2));
  EXPECT_TRUE(validate_params(schema(), set.view()).empty());
}

TEST(Params, EveryProblemIsReportedNamingTheParameter) {
  ParamSet set;
  set.set("max_distance", ParamValue::Double(7.5));
  set.set("max_iter", ParamValue::Double(3.5));
  set.set("mode", ParamValue::Enum("plane"));
  set.set("K", ParamValue::Array({1, 2, 3, 4}, 2, 2));
  set.set("colour", ParamValue::Bool(true));
  EXPECT_THAT(
      validate_params(schema(), set.view()),
      ElementsAre("parameter 'max_distance': expected double in [0, 5] [m], got 7.5",
                  "parameter 'max_iter': expected integer in [1, 1000], got double 3.5",
                  "parameter 'mode': expected enum {point_to_point, point_to_line}, got \"plane\"",
                  "parameter 'K': expected double array 3x3, got 2x2",
                  "parameter 'colour': unknown (known: max_distance, max_iter, mode, K, weights, "
                  "classes, verbose)"));
}

TEST(Params, NonFiniteValuesAreRejected) {
  ParamSet set;
  set.set("max_distance", ParamValue::Double(std::nan("")));
  EXPECT_THAT(validate_params(schema(), set.view()),
              ElementsAre("parameter 'max_distance': expected double in [0, 5] [m], got nan"));
}

TEST(Params, ReaderFallsBackToDefaults) {
  const auto specs = schema();
  ParamSet set;
  set.set("max_iter", ParamValue::Int(5));
  const Params p(&specs, set.view());
  EXPECT_EQ(p.get_int("max_iter"), 5);
  EXPECT_TRUE(p.is_set("max_iter"));
  EXPECT_FALSE(p.is_set("max_distance"));
  EXPECT_DOUBLE_EQ(p.get_double("max_distance"), 0.5);
  EXPECT_EQ(p.get_string("mode"), "point_to_point");
  EXPECT_THAT(p.get_string_list("classes"), ElementsAre("lane", "slot"));
  EXPECT_EQ(p.get_array("K").size(), 9u);
  EXPECT_FALSE(p.get_bool("verbose"));
}

TEST(Params, ReaderNamesUndeclaredAndMistypedParameters) {
  const auto specs = schema();
  const Params p(&specs, nullptr);
  EXPECT_THROW(
      {
        try {
          p.get_double("missing");
        } catch (const Error& e) {
          EXPECT_STREQ(e.what(), "parameter 'missing': not declared by the plugin");
          throw;
        }
      },
      Error);
  EXPECT_THROW(p.get_bool("mode"), Error);
}

TEST(Params, ValuesSurviveCopiesAndRoundTripThroughViews) {
  ParamValue list = ParamValue::StringList({"a", "bb"});
  const ParamValue copy = list;
  list = ParamValue::Int(3);
  const avm_param_value v = copy.view();
  ASSERT_EQ(v.string_count, 2u);
  EXPECT_STREQ(v.string_list[1], "bb");
  EXPECT_EQ(ParamValue::FromView(v).to_string(), "[\"a\", \"bb\"]");
  EXPECT_EQ(ParamValue::Double(0.1).to_string(), "0.1");
  EXPECT_EQ(ParamValue::Array({1, 2.5}, 1, 2).to_string(), "[1, 2.5]");
}

TEST(Params, ExpectationDescribesShapeRangeAndUnit) {
  const auto specs = schema();
  EXPECT_EQ(specs[0].expectation(), "double in [0, 5] [m]");
  EXPECT_EQ(specs[4].expectation(), "double array Nx2");
  EXPECT_EQ(specs[6].expectation(), "bool");
}

}  // namespace
}  // namespace avm::sdk
