// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/nearest_name.h"

#include <gtest/gtest.h>

namespace avm::config {
namespace {

TEST(NearestName, EditDistanceCountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("thread", "threads"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
}

TEST(NearestName, SuggestsOnlyLikelyTypos) {
  const std::vector<std::string> keys = {"mode", "threads", "strict", "reorder_window_s"};
  EXPECT_EQ(nearest_name("thread", keys), "threads");
  EXPECT_EQ(nearest_name("reorder_windows", keys), "reorder_window_s");
  EXPECT_EQ(nearest_name("mod", keys), "mode");
  EXPECT_EQ(nearest_name("icp", keys), "");
  EXPECT_EQ(nearest_name("ab", {"cd"}), "");  // two edits of two letters is a different word
  EXPECT_EQ(nearest_name("x", {}), "");
}

TEST(NearestName, JoinsNames) {
  EXPECT_EQ(join_names({"a", "b"}), "a, b");
  EXPECT_EQ(join_names({}), "none");
}

}  // namespace
}  // namespace avm::config
