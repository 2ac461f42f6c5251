// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/schema.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace avm::config {
namespace {

using sdk::ParamSpec;

Field example() {
  return section_field(
      "", "root",
      {value_field(ParamSpec::Int("n", 3, "", "a count").range(1, 9), Presence::kRequired),
       path_list_field("dirs", "folders", PathBase::kFile),
       plugin_slot_field("matcher", AVM_FAMILY_MATCHER, "registration"),
       records_field("items", "things", {value_field(ParamSpec::String("name", "", "its name"))},
                     "name", {"name"}, 0, "")});
}

TEST(Schema, FindsChildren) {
  const Field root = example();
  ASSERT_NE(root.child("matcher"), nullptr);
  EXPECT_EQ(root.child("matcher")->kind, FieldKind::kSection);
  EXPECT_EQ(root.child("matcher")->child("plugin")->family, AVM_FAMILY_MATCHER);
  EXPECT_EQ(root.child("matcher")->child("params")->plugin_field, "plugin");
  EXPECT_EQ(root.child("nope"), nullptr);
  EXPECT_THAT(root.child_names(), ::testing::ElementsAre("n", "dirs", "matcher", "items"));
}

TEST(Schema, ListsEveryKeyPath) {
  EXPECT_THAT(schema_key_paths(example()),
              ::testing::ElementsAre("n", "dirs", "matcher", "matcher.plugin", "matcher.params",
                                     "items[]", "items[].name"));
}

TEST(Schema, DescribesEachKey) {
  const std::string text = describe_schema(example());
  EXPECT_THAT(text, ::testing::HasSubstr("n: integer in [1, 9], required: a count\n"));
  EXPECT_THAT(
      text, ::testing::HasSubstr("dirs: string list, default [], relative to the file: folders\n"));
  EXPECT_THAT(text, ::testing::HasSubstr(
                        "matcher.plugin: matcher plugin name (\"\" = off): the matcher plugin; "
                        "\"\" = stage off\n"));
}

}  // namespace
}  // namespace avm::config
