// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/document.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace avm::config {
namespace {

TEST(Document, NodesKnowTheirOneBasedPositions) {
  const DocNode root = parse_document("a: 1\nb:\n  c: [x, 'y']\n", "f.yaml");
  ASSERT_TRUE(root.is_map());
  ASSERT_EQ(root.entries.size(), 2u);
  EXPECT_EQ(root.entries[0].key_location.to_string(), "f.yaml:1:1");
  EXPECT_EQ(root.at("a").location.to_string(), "f.yaml:1:4");
  const DocNode& c = root.at("b").at("c");
  ASSERT_TRUE(c.is_sequence());
  EXPECT_EQ(c.location.to_string(), "f.yaml:3:6");
  EXPECT_EQ(c.items[1].location.to_string(), "f.yaml:3:10");
  EXPECT_FALSE(c.items[0].quoted);
  EXPECT_TRUE(c.items[1].quoted);
}

TEST(Document, AnEmptyValueIsLocatedAtItsKey) {
  // yaml-cpp marks an empty value where the next token starts (the next line).
  const DocNode root = parse_document("a:\nb: 2\n", "f.yaml");
  EXPECT_TRUE(root.at("a").is_null());
  EXPECT_EQ(root.at("a").location.to_string(), "f.yaml:1:1");
}

TEST(Document, TaggedScalarsAreStringsAndDuplicatesAreKept) {
  const DocNode root = parse_document("a: !!str 5\na: 6\n", "f.yaml");
  ASSERT_EQ(root.entries.size(), 2u);
  EXPECT_TRUE(root.entries[0].value.quoted);
  EXPECT_EQ(root.find("a")->scalar, "5");  // the first
}

TEST(Document, SyntaxErrorThrowsWithItsPosition) {
  try {
    parse_document("a: [1, 2\n", "f.yaml");
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_THAT(e.problems()[0].to_string(),
                ::testing::StartsWith("f.yaml:2:1: YAML syntax error: "));
  }
}

TEST(Document, EmptyTextIsNull) {
  const DocNode root = parse_document("", "f.yaml");
  EXPECT_TRUE(root.is_null());
  EXPECT_EQ(root.location.to_string(), "f.yaml:1:1");
}

TEST(Document, OverrideValuesAreLocatedAtTheOverride) {
  Location origin;
  origin.override_text = "--set a={b: [1, 2]}";
  const DocNode v = parse_override_value("{b: [1, 2]}", origin);
  ASSERT_TRUE(v.is_map());
  EXPECT_EQ(v.entries[0].key_location.to_string(), "--set a={b: [1, 2]}");
  EXPECT_EQ(v.at("b").items[1].location.to_string(), "--set a={b: [1, 2]}");
  const DocNode empty = parse_override_value("", origin);
  EXPECT_TRUE(empty.is_scalar());
  EXPECT_EQ(empty.scalar, "");
  EXPECT_THROW(parse_override_value("[1,", origin), ConfigError);
}

TEST(Document, SameContentIgnoresPositionsButNotMeaning) {
  EXPECT_TRUE(
      same_content(parse_document("a: [1, x]", "one"), parse_document("a:\n  - 1\n  - x", "two")));
  EXPECT_TRUE(same_content(parse_document("a: x", "f"), parse_document("a: \"x\"", "f")));
  EXPECT_FALSE(same_content(parse_document("a: 1", "f"), parse_document("a: \"1\"", "f")));
  EXPECT_FALSE(same_content(parse_document("a: 1", "f"), parse_document("b: 1", "f")));
}

TEST(Document, DescribesNodesForMessages) {
  const DocNode root = parse_document("a: abc\nb: [1]\nc: {}\nd:\n", "f");
  EXPECT_EQ(describe_node(root.at("a")), "\"abc\"");
  EXPECT_EQ(describe_node(root.at("b")), "a list");
  EXPECT_EQ(describe_node(root.at("c")), "a map");
  EXPECT_EQ(describe_node(root.at("d")), "nothing");
}

TEST(Document, AtThrowsForAMissingKey) {
  EXPECT_THROW(parse_document("a: 1", "f").at("b"), std::out_of_range);
}

TEST(Document, RelocateMovesEveryNode) {
  DocNode n = parse_document("a: {b: [1]}", "f");
  Location l;
  l.file = "g";
  relocate(&n, l);
  EXPECT_EQ(n.at("a").at("b").items[0].location.file, "g");
  EXPECT_EQ(n.at("a").entries[0].key_location.file, "g");
}

}  // namespace
}  // namespace avm::config
