// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The keyframe filter's measure (class-aware 10 cm cells moved by the relative pose; the BEV
// footprint when points are few), its fallbacks, and the per-class voxel filter.
#include "framework/frontend/keyframe_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "framework/frontend/tracker.h"

namespace avm::frontend {
namespace {

avm_point point(double x, double y, uint8_t class_id) {
  avm_point p{};
  p.x = static_cast<float>(x);
  p.y = static_cast<float>(y);
  p.class_id = class_id;
  p.weight = 1.0f;
  return p;
}

// A slot line along x from x0 to x1 at y, one point every 2 cm, in cell centres' rows.
std::vector<avm_point> line(double x0, double x1, double y, uint8_t class_id) {
  std::vector<avm_point> out;
  for (double x = x0; x < x1; x += 0.02) out.push_back(point(x, y, class_id));
  return out;
}

Eigen::Isometry3d pose(double x, double y, double yaw_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  return T;
}

const Footprint kFootprint{-7.0, 10.0, -7.0, 7.0};

TEST(KeyframeFilterTest, FirstFrameIsAKeyframe) {
  KeyframeFilter filter({}, kFootprint);
  const std::vector<avm_point> pts = line(0.0, 4.0, 1.05, 2);
  const KeyframeDecision d = filter.consider(0, pose(0, 0, 0), pts.data(), pts.size());
  EXPECT_TRUE(d.keyframe);
  EXPECT_EQ(d.reason, KeyframeReason::kFirst);
}

TEST(KeyframeFilterTest, DifferenceIsMeasuredAfterTheMotion) {
  // The world holds a line at y = 1.05 from x = 0 to 4 (odom). The vehicle moves 1 m forward:
  // in its own frame the line is 1 m further back, the same cells after the motion.
  KeyframeFilter filter({}, kFootprint);
  const std::vector<avm_point> first = line(0.0, 4.0, 1.05, 2);
  filter.consider(0, pose(0, 0, 0), first.data(), first.size());
  const std::vector<avm_point> moved = line(-1.0, 3.0, 1.05, 2);
  const KeyframeDecision same = filter.measure(pose(1.0, 0, 0), moved.data(), moved.size());
  EXPECT_FALSE(same.footprint);
  EXPECT_LT(same.difference, 0.05);
  // The same pixels without the motion (an unregistered comparison) are 25 % new cells.
  const KeyframeDecision unregistered = filter.measure(pose(0, 0, 0), moved.data(), moved.size());
  EXPECT_NEAR(unregistered.difference, 0.25, 0.03);
}

TEST(KeyframeFilterTest, ClassesAreCellsOfTheirOwn) {
  KeyframeFilter filter({}, kFootprint);
  const std::vector<avm_point> slot = line(0.0, 4.0, 1.05, 2);
  filter.consider(0, pose(0, 0, 0), slot.data(), slot.size());
  const std::vector<avm_point> lane = line(0.0, 4.0, 1.05, 1);  // same place, other class
  const KeyframeDecision d = filter.consider(1'000'000, pose(0, 0, 0), lane.data(), lane.size());
  EXPECT_DOUBLE_EQ(d.difference, 1.0);
  EXPECT_TRUE(d.keyframe);
  EXPECT_EQ(d.reason, KeyframeReason::kDifference);
}

TEST(KeyframeFilterTest, NewMarkingsBeyondTheThresholdMakeAKeyframe) {
  KeyframeFilter filter({}, kFootprint);
  std::vector<avm_point> pts = line(0.0, 4.0, 1.05, 2);
  filter.consider(0, pose(0, 0, 0), pts.data(), pts.size());
  const std::vector<avm_point> extra = line(0.0, 3.0, -2.05, 3);  // 3 m of new zebra
  pts.insert(pts.end(), extra.begin(), extra.end());
  const KeyframeDecision d = filter.consider(100'000'000, pose(0, 0, 0), pts.data(), pts.size());
  EXPECT_NEAR(d.difference, 3.0 / 7.0, 0.02);
  EXPECT_FALSE(d.keyframe);  // 0.43 ≤ 0.5
  const std::vector<avm_point> more = line(0.0, 3.0, -3.05, 3);
  pts.insert(pts.end(), more.begin(), more.end());
  const KeyframeDecision e = filter.consider(200'000'000, pose(0, 0, 0), pts.data(), pts.size());
  EXPECT_NEAR(e.difference, 6.0 / 10.0, 0.02);
  EXPECT_TRUE(e.keyframe);
}

TEST(KeyframeFilterTest, BareFloorComparesFootprints) {
  KeyframeFilter filter({}, kFootprint);  // 17 m long footprint
  filter.consider(0, pose(0, 0, 0), nullptr, 0);
  const KeyframeDecision near = filter.consider(1, pose(4.25, 0, 0), nullptr, 0);
  EXPECT_TRUE(near.footprint);
  EXPECT_NEAR(near.difference, 0.25, 0.02);
  EXPECT_FALSE(near.keyframe);
  const KeyframeDecision far = filter.consider(2, pose(9.0, 0, 0), nullptr, 0);
  EXPECT_NEAR(far.difference, 9.0 / 17.0, 0.02);
  EXPECT_TRUE(far.keyframe);
  // A 9 m move is over the 5 m fallback too; the difference is the first trigger checked.
  EXPECT_EQ(far.reason, KeyframeReason::kDifference);
}

TEST(KeyframeFilterTest, FallbacksFireWhateverTheDifference) {
  KeyframeFilterOptions o;
  o.min_difference = 0.99;
  KeyframeFilter filter(o, Footprint{});  // no footprint: the difference stays 0
  filter.consider(0, pose(0, 0, 0), nullptr, 0);
  EXPECT_FALSE(filter.consider(1'000'000'000, pose(4.9, 0, 0), nullptr, 0).keyframe);
  EXPECT_EQ(filter.consider(1'100'000'000, pose(5.1, 0, 0), nullptr, 0).reason,
            KeyframeReason::kTranslation);
  EXPECT_EQ(filter.consider(1'200'000'000, pose(5.1, 0, 31.0), nullptr, 0).reason,
            KeyframeReason::kRotation);
  EXPECT_FALSE(filter.consider(6'000'000'000, pose(5.1, 0, 31.0), nullptr, 0).keyframe);
  EXPECT_EQ(filter.consider(6'300'000'000, pose(5.1, 0, 31.0), nullptr, 0).reason,
            KeyframeReason::kInterval);
}

TEST(KeyframeFilterTest, InvalidOptionsNameTheKey) {
  KeyframeFilterOptions o;
  o.min_difference = 1.5;
  try {
    KeyframeFilter filter(o, kFootprint);
    FAIL() << "accepted min_difference 1.5";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("frontend.keyframe.min_difference"), std::string::npos);
  }
}

TEST(VoxelFilterTest, OneCentroidPerCellAndClassInCellOrder) {
  const std::vector<avm_point> pts = {point(0.01, 0.01, 1), point(0.03, 0.05, 1),
                                      point(0.02, 0.02, 2), point(0.25, 0.01, 1),
                                      point(0.05, 0.05, 0), point(0.05, 0.05, 255)};
  const std::vector<avm_point> out = voxel_filter(pts.data(), pts.size(), 0.1);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_FLOAT_EQ(out[0].x, 0.02f);
  EXPECT_FLOAT_EQ(out[0].y, 0.03f);
  EXPECT_EQ(out[0].class_id, 1);
  EXPECT_EQ(out[1].class_id, 2);
  EXPECT_FLOAT_EQ(out[2].x, 0.25f);
  std::vector<avm_point> reversed(pts.rbegin(), pts.rend());
  const std::vector<avm_point> again = voxel_filter(reversed.data(), reversed.size(), 0.1);
  ASSERT_EQ(again.size(), out.size());
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(again[i].class_id, out[i].class_id);
    EXPECT_NEAR(again[i].x, out[i].x, 1e-6);
  }
}

}  // namespace
}  // namespace avm::frontend
