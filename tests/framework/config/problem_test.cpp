// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/problem.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace avm::config {
namespace {

Location at(const std::string& file, int line, int column) {
  Location l;
  l.file = file;
  l.line = line;
  l.column = column;
  return l;
}

Location by_override(const std::string& text, const std::string& key, size_t order) {
  Location l;
  l.override_text = "--set " + text;
  l.override_key = key;
  l.override_order = order;
  return l;
}

TEST(Problem, ReadsFileLineColumnKeyAndMessage) {
  EXPECT_EQ((Problem{at("configs/x.yaml", 12, 14), "frontend.matcher.params.max_iter",
                     "expected integer in [1, 1000], got \"abc\""})
                .to_string(),
            "configs/x.yaml:12:14: frontend.matcher.params.max_iter: expected integer in "
            "[1, 1000], got \"abc\"");
  EXPECT_EQ((Problem{at("x.yaml", 0, 0), "", "cannot read: No such file"}).to_string(),
            "x.yaml: cannot read: No such file");
  EXPECT_EQ((Problem{Location{}, "seed", "missing"}).to_string(), "seed: missing");
}

TEST(Problem, AnOverrideIsNamedInsteadOfAPositionAndItsKeyIsNotRepeated) {
  const Location ov = by_override("frontend.icp.max_iter=abc", "frontend.icp.max_iter", 0);
  EXPECT_EQ((Problem{ov, "frontend.icp.max_iter", "expected integer"}).to_string(),
            "--set frontend.icp.max_iter=abc: expected integer");
  EXPECT_EQ((Problem{ov, "frontend.icp", "unknown key \"icp\""}).to_string(),
            "--set frontend.icp.max_iter=abc: frontend.icp: unknown key \"icp\"");
}

TEST(Problem, SortsByPositionThenOverridesInTheOrderGiven) {
  std::vector<Problem> problems = {
      {by_override("b=1", "b", 1), "b", "second override"},
      {at("x.yaml", 9, 1), "z", "late"},
      {by_override("a=1", "a", 0), "a", "first override"},
      {at("x.yaml", 2, 5), "y", "early, found first"},
      {at("x.yaml", 2, 5), "y", "early, found second"},
      {at("x.yaml", 2, 3), "x", "earliest"},
  };
  sort_problems(&problems);
  std::vector<std::string> messages;
  messages.reserve(problems.size());
  for (const auto& p : problems) {
    messages.push_back(p.message);
  }
  EXPECT_THAT(messages,
              ::testing::ElementsAre("earliest", "early, found first", "early, found second",
                                     "late", "first override", "second override"));
}

TEST(ConfigError, WhatIsOneProblemPerLine) {
  const ConfigError e({{at("x.yaml", 1, 1), "a", "one"}, {at("x.yaml", 2, 1), "b", "two"}});
  EXPECT_STREQ(e.what(), "x.yaml:1:1: a: one\nx.yaml:2:1: b: two");
  EXPECT_EQ(e.problems().size(), 2u);
}

}  // namespace
}  // namespace avm::config
