// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/override.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "framework/config/document_emitter.h"

namespace avm::config {
namespace {

using ::testing::ElementsAre;

const Field& schema() {
  static const Field root = section_field(
      "", "",
      {section_field("a", "", {value_field(sdk::ParamSpec::Int("b", 0, "", ""))}),
       records_field("cams", "", {value_field(sdk::ParamSpec::String("name", "", ""))}, "name", {},
                     0, ""),
       records_field("classes", "", {value_field(sdk::ParamSpec::String("name", "", ""))}, "name",
                     {}, 0, "[{name: x}, {name: y}]"),
       free_map_field("free", "")});
  return root;
}

// The document after the overrides, as YAML, or the problems.
std::string apply(const std::string& yaml, const std::vector<std::string>& texts,
                  std::vector<std::string>* problems = nullptr) {
  DocNode root = parse_document(yaml, "f");
  std::vector<Problem> found;
  for (size_t i = 0; i < texts.size(); ++i) {
    if (auto o = parse_override(texts[i], &found, i)) {
      apply_override(*o, schema(), &root, &found);
    }
  }
  if (problems != nullptr) {
    for (const auto& p : found) {
      problems->push_back(p.to_string());
    }
  }
  return emit_document(root);
}

TEST(Override, ParsesKeyAndYamlValue) {
  std::vector<Problem> problems;
  const auto o = parse_override("a.b=[1, x]", &problems, 3);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->path, "a.b");
  EXPECT_EQ(o->origin.to_string(), "--set a.b=[1, x]");
  EXPECT_EQ(o->origin.override_key, "a.b");
  EXPECT_EQ(o->origin.override_order, 3u);
  ASSERT_TRUE(o->value.is_sequence());
  EXPECT_EQ(o->value.items[1].location.to_string(), "--set a.b=[1, x]");
  EXPECT_TRUE(parse_override("a.b=x=y", &problems));  // the first '=' splits
  EXPECT_TRUE(problems.empty());
}

TEST(Override, RejectsMalformedTexts) {
  std::vector<Problem> problems;
  EXPECT_FALSE(parse_override("a.b", &problems));
  EXPECT_FALSE(parse_override("=1", &problems));
  EXPECT_FALSE(parse_override("a..b=1", &problems));
  EXPECT_FALSE(parse_override("a.=1", &problems));
  EXPECT_FALSE(parse_override("a[]=1", &problems));
  EXPECT_FALSE(parse_override("a={b: 1", &problems));
  std::vector<std::string> lines;
  lines.reserve(problems.size());
  for (const auto& p : problems) {
    lines.push_back(p.to_string());
  }
  EXPECT_THAT(lines, ElementsAre("--set a.b: expected key.path=value",
                                 "--set =1: expected key.path=value with keys separated by '.', "
                                 "got \"\"",
                                 "--set a..b=1: expected key.path=value with keys separated by "
                                 "'.', got \"a..b\"",
                                 "--set a.=1: expected key.path=value with keys separated by '.', "
                                 "got \"a.\"",
                                 "--set a[]=1: expected key.path=value with keys separated by '.', "
                                 "got \"a[]\"",
                                 "--set a={b: 1: the value is not valid YAML: end of map flow not "
                                 "found"));
}

TEST(Override, SetsReplacesAndCreates) {
  EXPECT_EQ(apply("a: {b: 1}\n", {"a.b=2"}), "a:\n  b: 2\n");
  EXPECT_EQ(apply("", {"a.b=2"}), "a:\n  b: 2\n");
  EXPECT_EQ(apply("a: {b: 1}\n", {"a={b: 3}"}), "a:\n  b: 3\n");
  EXPECT_EQ(apply("a:\n", {"a.b=x y"}), "a:\n  b: x y\n");
  EXPECT_EQ(apply("", {"z.y=1"}), "z:\n  y: 1\n");  // validation reports the unknown key
  EXPECT_EQ(apply("", {"a.b="}), "a:\n  b: \"\"\n");
}

TEST(Override, SelectsRecordsByNameOrIndex) {
  const std::string cams = "cams: [{name: front, w: 1}, {name: rear, w: 2}]\n";
  EXPECT_EQ(apply(cams, {"cams.rear.w=5", "cams.0.w=6", "cams[1].name=back"}),
            "cams:\n  - name: front\n    w: 6\n  - name: back\n    w: 5\n");
  std::vector<std::string> problems;
  apply(cams, {"cams.left.w=1", "cams[5].w=1", "cams.front[0]=1"}, &problems);
  EXPECT_THAT(problems,
              ElementsAre("--set cams.left.w=1: no item \"left\" in cams (items: front, rear)",
                          "--set cams[5].w=1: no item \"5\" in cams (items: front, rear)",
                          "--set cams.front[0]=1: cams[0] is a map, not a list"));
}

TEST(Override, EditsTheDefaultOfAnAbsentRecordList) {
  EXPECT_EQ(apply("", {"classes.y.name=z"}), "classes:\n  - name: x\n  - name: z\n");
}

TEST(Override, BelowAFreeMapTheRestOfThePathIsOneKey) {
  EXPECT_EQ(apply("", {"free.cameras.front.params.fx=401.0", "free.bev.width_px=10"}),
            "free:\n  cameras.front.params.fx: 401.0\n  bev.width_px: 10\n");
  EXPECT_EQ(apply("free: {x.y: 1}\n", {"free.x.y=2"}), "free:\n  x.y: 2\n");
}

TEST(Override, CannotGoThroughAScalar) {
  std::vector<std::string> problems;
  apply("a: {b: 1}\n", {"a.b.c=1"}, &problems);
  apply("7\n", {"a=1"}, &problems);
  EXPECT_THAT(problems, ElementsAre("--set a.b.c=1: a.b is \"1\", not a map",
                                    "--set a=1: the document is \"7\", not a map"));
}

}  // namespace
}  // namespace avm::config
