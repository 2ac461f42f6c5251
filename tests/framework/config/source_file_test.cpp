// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/source_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "fake_plugin_schemas.h"

namespace avm::config {
namespace {

using ::testing::HasSubstr;

TEST(SourceFile, TheBuiltInFilesAreDefaultAndTheRigs) {
  EXPECT_THAT(builtin_file_names(),
              ::testing::IsSupersetOf(
                  {"<built-in>/configs/default.yaml", "<built-in>/configs/rigs/sim_garage.yaml"}));
  EXPECT_TRUE(source_file_exists("<built-in>/configs/rigs/sim_garage.yaml"));
  EXPECT_TRUE(source_file_exists("<built-in>/configs/rigs/../default.yaml"));
  EXPECT_FALSE(source_file_exists("<built-in>/configs/none.yaml"));
  EXPECT_THAT(read_source_file(kBuiltinDefaultConfig), HasSubstr("config_version: 1"));
}

TEST(SourceFile, UnknownBuiltInFileListsTheBuiltInOnes) {
  const auto problems = testing::problems_of([] { read_source_file("<built-in>/x.yaml"); });
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_THAT(problems[0], ::testing::StartsWith("<built-in>/x.yaml: cannot read: no such "
                                                 "built-in file (built in: "));
  EXPECT_THAT(problems[0], HasSubstr("<built-in>/configs/default.yaml"));
}

TEST(SourceFile, ReadsFilesAndSaysWhyNot) {
  EXPECT_THAT(read_source_file(std::string(AVM_TEST_DATA_DIR) + "/config/full.yaml"),
              HasSubstr("config_version: 1"));
  EXPECT_THAT(testing::problems_of([] { read_source_file(AVM_TEST_DATA_DIR); }),
              ::testing::ElementsAre(std::string(AVM_TEST_DATA_DIR) +
                                     ": cannot read: is a folder, not a file"));
}

TEST(SourceFile, ResolvesRelativePathsOnly) {
  EXPECT_EQ(resolve_path("rigs/a.yaml", "/x/configs"), "/x/configs/rigs/a.yaml");
  EXPECT_EQ(resolve_path("../a.yaml", "/x/configs"), "/x/a.yaml");
  EXPECT_EQ(resolve_path("/abs/./a.yaml", "/x"), "/abs/a.yaml");
  EXPECT_EQ(resolve_path("", "/x"), "");
  EXPECT_EQ(resolve_path("rigs/a.yaml", "<built-in>/configs"), "<built-in>/configs/rigs/a.yaml");
  EXPECT_EQ(resolve_path("<built-in>/configs/a.yaml", "/x"), "<built-in>/configs/a.yaml");
}

TEST(SourceFile, TheFolderOfAFile) {
  EXPECT_EQ(directory_of("<built-in>/configs/default.yaml"), "<built-in>/configs");
  EXPECT_EQ(directory_of("/a/b/c.yaml"), "/a/b");
  EXPECT_EQ(directory_of("c.yaml"), std::filesystem::current_path().generic_string());
}

}  // namespace
}  // namespace avm::config
