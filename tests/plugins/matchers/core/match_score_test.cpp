// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The match score's definition (plugins/matchers/core/match_score.h) pinned on hand-made
// clouds, and the options' validation (icp_options.h).
#include "plugins/matchers/core/match_score.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "plugins/matchers/core/icp_options.h"
#include "tests/plugins/matchers/core/semantic_scene.h"

namespace avm::matchers {
namespace {

using testing::make_point;

// Target: class 1 at (0, 0), (1, 0), (2, 0); class 2 at (0, 1); class 3 at (5, 5); class 6
// (weight 0) at (0, 0.02). Source at the identity: class 1 at (0, 0.05) and (1, 0.2), class 2
// at (2, 0) and (0, 1.08), background at (5, 5) (never part of the footprint).
//   footprint (0.5 m): (0,0) (0.05 away), (1,0) (0.2), (2,0) (0, other class), (0,1) (0.08);
//   not (5,5): only a background point is there; class 6 counts nowhere (weight 0).
//   matched (same class, 0.1 m): (0,0) yes, (1,0) no (0.2 m), (2,0) no (class), (0,1) yes.
//   With weights class 1 = 1, class 2 = 3: score = (1 + 3) / (1 + 1 + 1 + 3) = 2/3.
TEST(MatchScore, FollowsItsDefinitionOnAHandMadeCase) {
  const std::vector<avm_point> target = {make_point(0, 0, 1), make_point(1, 0, 1),
                                         make_point(2, 0, 1), make_point(0, 1, 2),
                                         make_point(5, 5, 3), make_point(0, 0.02, 6)};
  const std::vector<avm_point> source = {make_point(0, 0.05, 1), make_point(1, 0.2, 1),
                                         make_point(2, 0, 2), make_point(0, 1.08, 2),
                                         make_point(5, 5, 0)};
  SemanticTarget t;
  t.build(target.data(), target.size(), 0.4, 0.1);
  std::array<double, 256> weights{};
  weights[1] = 1.0;
  weights[2] = 3.0;
  weights[3] = 1.0;
  MatchScorer scorer;
  const ScoreResult r = scorer.score(t, source.data(), source.size(), {}, 0.5, weights);
  EXPECT_DOUBLE_EQ(r.score, 4.0 / 6.0);
  EXPECT_EQ(r.overlap_points, 4);

  // Moved by the pose: 0.06 m along y takes (0, 1.08) to 1.14 (unmatched: 0.14 m) and
  // (0, 0.05) to 0.11 (unmatched); nothing is matched.
  const ScoreResult moved =
      scorer.score(t, source.data(), source.size(), {0.0, 0.06, 0.0}, 0.5, weights);
  EXPECT_DOUBLE_EQ(moved.score, 0.0);
  EXPECT_EQ(moved.overlap_points, 4);

  // A footprint radius of 0.15 m drops (1, 0) (0.2 m from any source point): 4 / 5.
  const ScoreResult tight = scorer.score(t, source.data(), source.size(), {}, 0.15, weights);
  EXPECT_DOUBLE_EQ(tight.score, 4.0 / 5.0);
  EXPECT_EQ(tight.overlap_points, 3);

  // The match distance is inclusive at 0.1 m (float coordinates: within 1e-6 of it).
  const std::vector<avm_point> at_limit = {make_point(0, 0.0999999, 1)};
  const std::vector<avm_point> one = {make_point(0, 0, 1)};
  SemanticTarget t1;
  t1.build(one.data(), one.size(), 0.4, 0.1);
  EXPECT_DOUBLE_EQ(scorer.score(t1, at_limit.data(), 1, {}, 0.5, weights).score, 1.0);
  const std::vector<avm_point> beyond = {make_point(0, 0.1001, 1)};
  EXPECT_DOUBLE_EQ(scorer.score(t1, beyond.data(), 1, {}, 0.5, weights).score, 0.0);

  // No overlap at all: 0.
  const std::vector<avm_point> far = {make_point(50, 50, 1)};
  const ScoreResult none = scorer.score(t, far.data(), far.size(), {}, 0.5, weights);
  EXPECT_EQ(none.score, 0.0);
  EXPECT_EQ(none.overlap_points, 0);
}

TEST(IcpOptions, DefaultsAreValidAndEveryProblemIsNamed) {
  EXPECT_TRUE(validate_icp_options(defaults_for(IcpVariant::kPointToLine)).empty());
  EXPECT_TRUE(validate_icp_options(defaults_for(IcpVariant::kPointToPoint)).empty());
  IcpOptions o;
  o.max_iterations = 0;
  o.min_correspondence_distance_m = 2.0;  // > max 1.0
  o.correspondence_distance_decay = 0.0;
  o.robust_scale_m = -1.0;
  o.line_max_eigen_ratio = 1.0;
  o.degeneracy_threshold = 2.0;
  o.covariance_scale = 0.0;
  o.min_points = 2;
  o.overlap_radius_m = 0.05;
  o.class_weights[0] = 1.0;
  const std::vector<std::string> problems = validate_icp_options(o);
  const std::string all = [&] {
    std::string s;
    for (const auto& p : problems) {
      s += p + "\n";
    }
    return s;
  }();
  for (const char* key :
       {"'max_iterations'", "'min_correspondence_distance_m'", "'correspondence_distance_decay'",
        "'robust_scale_m'", "'line_max_eigen_ratio'", "'degeneracy_threshold'",
        "'covariance_scale'", "'min_points'", "'overlap_radius_m'", "'class_weights'"}) {
    EXPECT_NE(all.find(key), std::string::npos) << key << " missing from:\n" << all;
  }
  EXPECT_THROW(check_icp_options(o), std::invalid_argument);
}

TEST(IcpOptions, ClassWeightRowsAreChecked) {
  std::array<double, 256> w{};
  std::vector<std::string> problems;
  class_weights_from_rows({1, 2.0, 4, 0.5}, &w, &problems);
  EXPECT_TRUE(problems.empty());
  EXPECT_EQ(w[1], 2.0);
  EXPECT_EQ(w[4], 0.5);
  EXPECT_EQ(w[2], 0.0);
  for (const std::vector<double>& bad : {std::vector<double>{0, 1.0},
                                         {255, 1.0},
                                         {1.5, 1.0},
                                         {1, -1.0},
                                         {1, 1.0, 1, 2.0},
                                         {1, 0.0},
                                         {}}) {
    problems.clear();
    class_weights_from_rows(bad, &w, &problems);
    ASSERT_FALSE(problems.empty());
    EXPECT_NE(problems.front().find("'class_weights'"), std::string::npos) << problems.front();
  }
}

}  // namespace
}  // namespace avm::matchers
