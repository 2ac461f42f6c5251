// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/association.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace avm::eval {
namespace {

using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;
constexpr std::int64_t kMs = 1'000'000;

std::vector<io::StampedPose> AtStamps(const std::vector<std::int64_t>& stamps_ns) {
  std::vector<io::StampedPose> poses(stamps_ns.size());
  for (std::size_t k = 0; k < stamps_ns.size(); ++k) {
    poses[k].stamp_ns = stamps_ns[k];
    poses[k].p_ref_body.x() = static_cast<double>(k);
  }
  return poses;
}

template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Association, PairsMutualNearestNeighboursWithinMaxDt) {
  // gt 2 (200 ms) is nearest to est 2 (195 ms, 5 ms) rather than est 3 (209 ms, 9 ms); gt 3
  // (300 ms) has est 3 as nearest but 91 ms > 10 ms and est 3 prefers gt 2 anyway.
  const Association a =
      associate_by_stamp(AtStamps({0, 100 * kMs, 200 * kMs, 300 * kMs}),
                       AtStamps({3 * kMs, 104 * kMs, 195 * kMs, 209 * kMs, 500 * kMs}));
  EXPECT_EQ(a.pairs, (Pairs{{0, 0}, {1, 1}, {2, 2}}));
  EXPECT_EQ(a.matched(), 3u);
  EXPECT_EQ(a.unmatched_ground_truth, 1u);
  EXPECT_EQ(a.unmatched_estimate, 2u);
}

TEST(Association, MaxDtIsInclusive) {
  AssociationOptions options;
  options.max_dt_ns = 10 * kMs;
  EXPECT_EQ(associate_by_stamp(AtStamps({0}), AtStamps({10 * kMs}), options).matched(), 1u);
  EXPECT_EQ(associate_by_stamp(AtStamps({0}), AtStamps({10 * kMs + 1}), options).matched(), 0u);
  options.max_dt_ns = 0;
  EXPECT_EQ(associate_by_stamp(AtStamps({5}), AtStamps({5}), options).matched(), 1u);
}

TEST(Association, EquidistantStampsGoToTheEarlierOne) {
  // est 5 ms is 5 ms from both gt 0 and gt 10 ms: it pairs with gt 0.
  const Association a = associate_by_stamp(AtStamps({0, 10 * kMs}), AtStamps({5 * kMs}));
  EXPECT_EQ(a.pairs, (Pairs{{0, 0}}));
  EXPECT_EQ(a.unmatched_ground_truth, 1u);
}

TEST(Association, IsOneToOneAndNeverCrosses) {
  // Greedy smallest-|dt|-first would pair (gt 2 ms, est 1.5 ms) and then (gt 0, est 3 ms), a
  // crossing pair; mutual nearest neighbours keep only the first.
  const Association a = associate_by_stamp(AtStamps({0, 2 * kMs}), AtStamps({1'500'000, 3 * kMs}));
  EXPECT_EQ(a.pairs, (Pairs{{1, 0}}));
}

TEST(Association, HighRateEstimatePairsTheCoincidentStamp) {
  std::vector<std::int64_t> gt;
  std::vector<std::int64_t> est;
  gt.reserve(10);
  est.reserve(100);
  for (int k = 0; k < 10; ++k) {
    gt.push_back(kMs * 10 * k);
  }
  for (int k = 0; k < 100; ++k) {
    est.push_back(k * kMs);
  }
  const Association a = associate_by_stamp(AtStamps(gt), AtStamps(est));
  ASSERT_EQ(a.matched(), 10u);
  for (std::size_t k = 0; k < 10; ++k) {
    EXPECT_EQ(a.pairs[k], std::make_pair(k, 10 * k));
  }
  EXPECT_EQ(a.unmatched_estimate, 90u);
}

TEST(Association, ExtremeStampsDoNotOverflow) {
  const std::int64_t lo = std::numeric_limits<std::int64_t>::min();
  const std::int64_t hi = std::numeric_limits<std::int64_t>::max();
  const Association a = associate_by_stamp(AtStamps({lo, hi}), AtStamps({lo + 1, hi}));
  EXPECT_EQ(a.pairs, (Pairs{{0, 0}, {1, 1}}));
}

TEST(Association, ValidatesInput) {
  EXPECT_EQ(ErrorOf([] { associate_by_stamp({}, AtStamps({0})); }),
            "ground truth trajectory is empty");
  EXPECT_EQ(ErrorOf([] { associate_by_stamp(AtStamps({0}), {}); }), "estimated trajectory is empty");
  EXPECT_EQ(ErrorOf([] {
              associate_by_stamp(AtStamps({0}), AtStamps({0, 2 * kMs, 2 * kMs}));
            }),
            "estimated pose 2 (stamp 0.002000000) is not later than the previous pose (stamp "
            "0.002000000)");
  std::vector<io::StampedPose> nan_pose = AtStamps({0, kMs});
  nan_pose[1].p_ref_body.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ErrorOf([&] { associate_by_stamp(nan_pose, AtStamps({0})); }),
            "ground truth pose 1 (stamp 0.001000000) has a non-finite value");
  std::vector<io::StampedPose> bad_q = AtStamps({0});
  bad_q[0].q_ref_body.coeffs() << 0.0, 0.0, 0.0, 0.5;
  EXPECT_EQ(ErrorOf([&] { associate_by_stamp(AtStamps({0}), bad_q); }),
            "estimated pose 0 (stamp 0.000000000) has a quaternion of norm 0.500000, not 1");
  AssociationOptions negative;
  negative.max_dt_ns = -1;
  EXPECT_EQ(ErrorOf([&] { associate_by_stamp(AtStamps({0}), AtStamps({0}), negative); }),
            "association max_dt_ns must be >= 0, got -1");
}

TEST(Association, MatchTrajectoriesReturnsPosePairsOrThrowsWhenNoneMatch) {
  const MatchedTrajectory m =
      match_trajectories(AtStamps({0, 100 * kMs}), AtStamps({2 * kMs, 50 * kMs, 101 * kMs}));
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m.stamps_ns, (std::vector<std::int64_t>{0, 100 * kMs}));
  EXPECT_EQ(m.T_world_body[1].translation().x(), 1.0);
  EXPECT_EQ(m.T_ref_body[1].translation().x(), 2.0);  // est index 2
  EXPECT_EQ(m.unmatched_estimate, 1u);
  EXPECT_EQ(ErrorOf([] { match_trajectories(AtStamps({0}), AtStamps({50 * kMs})); }),
            "no estimated pose within 0.010000000 s of any ground-truth pose (1 ground-truth, 1 "
            "estimated poses)");
}

TEST(Association, ValidateMatchedTrajectoryNamesTheMetric) {
  MatchedTrajectory m;
  EXPECT_EQ(ErrorOf([&] { validate_matched_trajectory(m, "ATE"); }), "ATE: no associated pose pairs");
  m.stamps_ns = {0};
  m.T_world_body = {Eigen::Isometry3d::Identity()};
  EXPECT_EQ(ErrorOf([&] { validate_matched_trajectory(m, "RPE"); }),
            "RPE: 1 stamps but 1 ground-truth and 0 estimated poses");
}

}  // namespace
}  // namespace avm::eval
