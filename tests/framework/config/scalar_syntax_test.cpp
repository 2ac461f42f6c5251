// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/scalar_syntax.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "framework/config/document.h"

namespace avm::config {
namespace {

TEST(ScalarSyntax, ReadsTheYaml12CoreForms) {
  EXPECT_TRUE(is_yaml_null("~"));
  EXPECT_TRUE(is_yaml_null(""));
  EXPECT_FALSE(is_yaml_null("none"));
  EXPECT_EQ(parse_yaml_bool("True"), true);
  EXPECT_EQ(parse_yaml_bool("FALSE"), false);
  EXPECT_FALSE(parse_yaml_bool("yes"));
  EXPECT_EQ(parse_yaml_int("-42"), -42);
  EXPECT_EQ(parse_yaml_int("+7"), 7);
  EXPECT_FALSE(parse_yaml_int("0x1F"));
  EXPECT_FALSE(parse_yaml_int("1,000"));
  EXPECT_FALSE(parse_yaml_int("99999999999999999999"));
  EXPECT_FALSE(parse_yaml_int("2.0"));
  EXPECT_EQ(parse_yaml_double("2"), 2.0);
  EXPECT_EQ(parse_yaml_double(".5"), 0.5);
  EXPECT_EQ(parse_yaml_double("1e-3"), 1e-3);
  EXPECT_EQ(parse_yaml_double("-.inf"), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(*parse_yaml_double(".NaN")));
  EXPECT_FALSE(parse_yaml_double("1e"));
  EXPECT_FALSE(parse_yaml_double("."));
  EXPECT_FALSE(parse_yaml_double("abc"));
  EXPECT_FALSE(parse_yaml_double("inf"));
  EXPECT_TRUE(plain_reads_as_string("abc"));
  EXPECT_FALSE(plain_reads_as_string("1.5"));
}

TEST(ScalarSyntax, DoublesReadBackExactlyAndAsFloats) {
  EXPECT_EQ(format_yaml_double(2.0), "2.0");
  EXPECT_EQ(format_yaml_double(0.1), "0.1");
  EXPECT_EQ(format_yaml_double(0.010524), "0.010524");
  EXPECT_EQ(format_yaml_double(1e-6), "1.0e-06");
  EXPECT_EQ(format_yaml_double(1e20), "1.0e+20");
  EXPECT_EQ(format_yaml_double(-std::numeric_limits<double>::infinity()), "-.inf");
  std::mt19937_64 rng(1);
  for (int i = 0; i < 20000; ++i) {
    const uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) {
      continue;
    }
    const std::string text = format_yaml_double(v);
    ASSERT_FALSE(parse_yaml_int(text)) << text;
    ASSERT_EQ(parse_yaml_double(text), v) << text;
  }
}

TEST(ScalarSyntax, StringsAreQuotedWhereTheyWouldReadOtherwise) {
  EXPECT_EQ(format_yaml_string("lane_line", false), "lane_line");
  EXPECT_EQ(format_yaml_string("/abs/path.yaml", false), "/abs/path.yaml");
  EXPECT_EQ(format_yaml_string("lane line", false), "lane line");
  EXPECT_EQ(format_yaml_string("", false), "\"\"");
  EXPECT_EQ(format_yaml_string("1", false), "\"1\"");
  EXPECT_EQ(format_yaml_string("true", false), "\"true\"");
  EXPECT_EQ(format_yaml_string("yes", false), "\"yes\"");
  EXPECT_EQ(format_yaml_string("null", false), "\"null\"");
  EXPECT_EQ(format_yaml_string("a: b", false), "\"a: b\"");
  EXPECT_EQ(format_yaml_string("a #b", false), "\"a #b\"");
  EXPECT_EQ(format_yaml_string("-x", false), "\"-x\"");
  EXPECT_EQ(format_yaml_string("a,b", false), "a,b");
  EXPECT_EQ(format_yaml_string("a,b", true), "\"a,b\"");
  EXPECT_EQ(format_yaml_string("say \"hi\"\n", false), "\"say \\\"hi\\\"\\n\"");
}

TEST(ScalarSyntax, FormattedStringsParseBackToThemselves) {
  for (const std::string s : {"plain",
                              "with space",
                              "",
                              "1",
                              "~",
                              "a: b",
                              "#x",
                              "[x]",
                              "x]",
                              "{",
                              "'q'",
                              "\"dq\"",
                              "back\\slash",
                              "tab\there",
                              " lead",
                              "trail ",
                              "*star",
                              "&amp",
                              "!bang",
                              "%p",
                              "@at",
                              "`tick",
                              "|",
                              ">",
                              "?",
                              "-",
                              "a -b",
                              "on",
                              "<built-in>/configs/x.yaml"}) {
    const DocNode block = parse_document("k: " + format_yaml_string(s, false), "f");
    EXPECT_EQ(block.at("k").scalar, s) << format_yaml_string(s, false);
    EXPECT_TRUE(block.at("k").quoted || plain_reads_as_string(block.at("k").scalar)) << s;
    const DocNode flow = parse_document("k: [" + format_yaml_string(s, true) + ", z]", "f");
    ASSERT_EQ(flow.at("k").items.size(), 2u) << s;
    EXPECT_EQ(flow.at("k").items[0].scalar, s) << format_yaml_string(s, true);
  }
}

}  // namespace
}  // namespace avm::config
