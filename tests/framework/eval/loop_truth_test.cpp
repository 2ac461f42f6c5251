// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/loop_truth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace avm::eval {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

Eigen::Isometry3d Planar(double x, double y, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  return T;
}

struct Scenario {
  LoopGroundTruth truth;
  std::vector<LoopClosure> loops;
};

// Keyframes 1..5 and submaps 10, 11 with known ground truth; each loop's estimate is the true
// T_submap_kf composed with a chosen error E (T_est = T_gt * E).
Scenario MakeScenario() {
  Scenario s;
  s.truth.T_world_kf = {{1, Planar(1, 2, 0.1)},
                        {2, Planar(5, 1, 0.5)},
                        {3, Planar(9, 9, 2.0)},
                        {4, Planar(-3, 4, -1.0)},
                        {5, Planar(0, 7, 3.0)}};
  s.truth.T_world_submap = {{10, Planar(0, 0, 0.3)}, {11, Planar(6, 6, -0.7)}};
  const auto loop = [&](std::int64_t kf, std::int64_t submap, const Eigen::Isometry3d& E,
                        bool accepted) {
    LoopClosure l;
    l.keyframe_id = kf;
    l.keyframe_stamp_ns = kf * 1'000'000'000;
    l.submap_id = submap;
    l.T_submap_kf = s.truth.T_world_submap.at(submap).inverse() * s.truth.T_world_kf.at(kf) * E;
    l.accepted = accepted;
    s.loops.push_back(l);
  };
  loop(1, 10, Eigen::Isometry3d::Identity(), true);   // true
  loop(2, 10, Planar(0.15, 0.2, 1.5 * kDeg), true);   // 0.25 m, 1.5 deg: true
  loop(2, 11, Planar(0.35, 0.0, 0.0), true);          // 0.35 m: false
  loop(3, 11, Planar(0.0, 0.1, 2.5 * kDeg), true);    // 2.5 deg: false
  loop(4, 10, Eigen::Isometry3d::Identity(), false);  // true but rejected by the detector
  loop(5, 11, Eigen::Isometry3d::Identity(), true);   // true, keyframe 5 has no opportunity
  return s;
}

TEST(LoopTruth, PrecisionAndRecallOnAConstructedList) {
  const Scenario s = MakeScenario();
  const LoopTruthResult r = evaluate_loops(s.loops, s.truth, {1, 2, 3, 4});
  ASSERT_EQ(r.verdicts.size(), 6u);
  EXPECT_TRUE(r.verdicts[0].is_true);
  EXPECT_TRUE(r.verdicts[1].is_true);
  EXPECT_NEAR(r.verdicts[1].translation_error_m, 0.25, 1e-12);
  EXPECT_NEAR(r.verdicts[1].yaw_error_rad, 1.5 * kDeg, 1e-12);
  EXPECT_FALSE(r.verdicts[2].is_true);
  EXPECT_NEAR(r.verdicts[2].translation_error_m, 0.35, 1e-12);
  EXPECT_FALSE(r.verdicts[3].is_true);
  EXPECT_TRUE(r.verdicts[4].is_true);
  EXPECT_TRUE(r.verdicts[5].is_true);
  // Accepted: loops 0, 1, 2, 3, 5; true among them: 0, 1, 5.
  EXPECT_EQ(r.accepted, 5u);
  EXPECT_EQ(r.true_accepted, 3u);
  EXPECT_DOUBLE_EQ(r.precision, 3.0 / 5.0);
  // Opportunities {1, 2, 3, 4}: keyframes 1 and 2 have a true accepted loop; 3 only a false one,
  // 4 only a rejected one.
  EXPECT_EQ(r.opportunities, 4u);
  EXPECT_EQ(r.recalled_keyframes, 2u);
  EXPECT_DOUBLE_EQ(r.recall, 2.0 / 4.0);
  EXPECT_EQ(r.true_rejected, 1u);
  EXPECT_EQ(r.recalled_outside_opportunities, 1u);
}

TEST(LoopTruth, ThresholdsAreInclusiveAndConfigurable) {
  LoopGroundTruth truth;
  truth.T_world_kf = {{1, Eigen::Isometry3d::Identity()}};
  truth.T_world_submap = {{2, Eigen::Isometry3d::Identity()}};
  LoopClosure loop;
  loop.keyframe_id = 1;
  loop.submap_id = 2;
  loop.T_submap_kf = Planar(0.3, 0.0, 0.0);
  EXPECT_TRUE(evaluate_loops({loop}, truth, {1}).verdicts[0].is_true);
  LoopTruthOptions strict;
  strict.max_translation_error_m = 0.1;
  EXPECT_FALSE(evaluate_loops({loop}, truth, {1}, strict).verdicts[0].is_true);
}

TEST(LoopTruth, RollAndPitchAreNotJudged) {
  LoopGroundTruth truth;
  truth.T_world_kf = {{1, Eigen::Isometry3d::Identity()}};
  truth.T_world_submap = {{2, Eigen::Isometry3d::Identity()}};
  LoopClosure loop;
  loop.keyframe_id = 1;
  loop.submap_id = 2;
  loop.T_submap_kf.linear() = Eigen::AngleAxisd(5 * kDeg, Eigen::Vector3d::UnitY()).matrix();
  const LoopTruthResult r = evaluate_loops({loop}, truth, {1});
  EXPECT_TRUE(r.verdicts[0].is_true);
  EXPECT_NEAR(r.verdicts[0].yaw_error_rad, 0.0, 1e-15);
}

TEST(LoopTruth, ZeroOverZeroIsNaN) {
  const LoopTruthResult r = evaluate_loops({}, {}, {});
  EXPECT_TRUE(std::isnan(r.precision));
  EXPECT_TRUE(std::isnan(r.recall));
  EXPECT_EQ(r.accepted, 0u);
  // Opportunities but no accepted loop: recall 0, precision undefined.
  const LoopTruthResult none = evaluate_loops({}, {}, {1, 2});
  EXPECT_EQ(none.recall, 0.0);
  EXPECT_TRUE(std::isnan(none.precision));
}

TEST(LoopTruth, MissingGroundTruthIsAnError) {
  Scenario s = MakeScenario();
  s.truth.T_world_submap.erase(11);
  try {
    evaluate_loops(s.loops, s.truth, {1});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "loop 2: no ground truth for submap 11");
  }
}

// An anchor: keyframe 3 as submap 10's keyframe, placed in the submap 0.4 m and 3 deg off its
// true pose (the submap's own drift). A loop of keyframe 1 that matches the paint keyframe 3 left
// there carries that offset: exact against the anchor, false from the origin.
TEST(LoopTruth, AnAnchorJudgesTheMatchApartFromTheSubmapsDrift) {
  Scenario s = MakeScenario();
  const Eigen::Isometry3d drift = Planar(0.4, 0.0, 3.0 * kDeg);
  const Eigen::Isometry3d T_world_submap = s.truth.T_world_submap.at(10);
  const Eigen::Isometry3d T_submap_anchor_true =
      T_world_submap.inverse() * s.truth.T_world_kf.at(3);
  LoopClosure l;
  l.keyframe_id = 1;
  l.submap_id = 10;
  l.anchor_keyframe_id = 3;
  l.T_submap_anchor = T_submap_anchor_true * drift;  // where the submap put keyframe 3
  // The keyframe 0.1 m from keyframe 3's paint, as the loop measured it.
  const Eigen::Isometry3d T_anchor_kf =
      s.truth.T_world_kf.at(3).inverse() * s.truth.T_world_kf.at(1);
  l.T_submap_kf = l.T_submap_anchor * T_anchor_kf * Planar(0.1, 0.0, 0.0);
  const LoopTruthResult r = evaluate_loops({l}, s.truth, {1});
  ASSERT_EQ(r.verdicts.size(), 1u);
  EXPECT_NEAR(r.verdicts[0].translation_error_m, 0.1, 1e-12);
  EXPECT_NEAR(r.verdicts[0].yaw_error_rad, 0.0, 1e-12);
  EXPECT_TRUE(r.verdicts[0].is_true);
  EXPECT_NEAR(r.verdicts[0].origin_yaw_error_rad, 3.0 * kDeg, 1e-12);
  EXPECT_FALSE(r.verdicts[0].origin_is_true);
  EXPECT_EQ(r.true_accepted, 1u);
  EXPECT_EQ(r.origin_true_accepted, 0u);

  l.anchor_keyframe_id = 7;
  try {
    evaluate_loops({l}, s.truth, {1});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "loop 0: no ground truth for anchor keyframe 7");
  }
  l.anchor_keyframe_id = 3;
  l.T_submap_anchor.translation().x() = std::nan("");
  EXPECT_THROW(evaluate_loops({l}, s.truth, {1}), std::invalid_argument);
}

}  // namespace
}  // namespace avm::eval
