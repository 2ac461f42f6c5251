// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The Table II map-accuracy metric (framework/eval/map_accuracy.h) on synthetic maps whose
// answer is known: a map exact up to a rigid motion has zero error; a map with a scale error
// s has MAE s × the mean distance between the surveyed points; a corner whose lines are missing
// is not found, and a point no keyframe saw is not observed.
#include "framework/eval/map_accuracy.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace avm::eval {
namespace {

using Eigen::Vector2d;

constexpr double kStep = 0.05;  // the map's point spacing, as the submaps' voxel filter

// Grid points inside a convex polygon (counter-clockwise), of `class_id`.
void fill(const std::vector<Vector2d>& polygon, int class_id, std::vector<io::MapPoint>* out) {
  Vector2d lo = polygon[0], hi = polygon[0];
  for (const Vector2d& v : polygon) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  for (double x = std::floor(lo.x() / kStep) * kStep; x <= hi.x(); x += kStep) {
    for (double y = std::floor(lo.y() / kStep) * kStep; y <= hi.y(); y += kStep) {
      bool inside = true;
      for (size_t i = 0; i < polygon.size(); ++i) {
        const Vector2d a = polygon[i], b = polygon[(i + 1) % polygon.size()];
        inside = inside && ((b - a).x() * (y - a.y()) - (b - a).y() * (x - a.x())) >= -1e-9;
      }
      if (inside) {
        io::MapPoint p;
        p.x = static_cast<float>(x);
        p.y = static_cast<float>(y);
        p.class_id = static_cast<uint8_t>(class_id);
        out->push_back(p);
      }
    }
  }
}

std::vector<Vector2d> rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// A garage strip along x: slot lines meeting in a T (corner at (3, 0)) and an L (corner at
// (10, 0)), a straight arrow (tip at (24.6, 0)), a zebra stripe (corner (30.225, 1.5)) and a
// stop line (end (40, 2)); keyframes every 10 m along y = 0.
struct Scene {
  std::vector<io::MapPoint> world_points;
  std::vector<SurveyedPoint> surveyed;
  std::vector<io::PlanarPose> T_world_keyframe;
};

Scene scene(bool drop_l_corner = false) {
  Scene s;
  const double w = 0.095;  // half a slot line's 0.19 m
  fill(rect(0.0, -w, 6.0, w), 2, &s.world_points);
  fill(rect(3.0 - w, w, 3.0 + w, 5.0), 2, &s.world_points);
  if (!drop_l_corner) {
    fill(rect(10.0 - w, -w, 16.0, w), 2, &s.world_points);
    fill(rect(10.0 - w, w, 10.0 + w, 5.0), 2, &s.world_points);
  }
  fill(rect(20.0, -0.15, 23.5, 0.15), 4, &s.world_points);
  fill({{23.5, -0.45}, {24.6, 0.0}, {23.5, 0.45}}, 4, &s.world_points);
  fill(rect(30.0 - 0.225, -1.5, 30.0 + 0.225, 1.5), 3, &s.world_points);
  fill(rect(40.0 - 0.15, -2.0, 40.0 + 0.15, 2.0), 5, &s.world_points);
  s.surveyed = {{"t", 2, "slot_corner", {3.0, 0.0}},   {"l", 2, "slot_corner", {10.0, 0.0}},
                {"a", 4, "arrow_tip", {24.6, 0.0}},    {"z", 3, "zebra_corner", {30.225, 1.5}},
                {"s", 5, "stop_line_end", {40.0, 2.0}}};
  for (double x = 0.0; x <= 40.0; x += 10.0) s.T_world_keyframe.push_back({x, 0.0, 0.0});
  return s;
}

const BevBox kBev{-8.0, 8.0, -6.0, 6.0};

// The map: the world through T_map_world (x, y, yaw) and a scale about the world origin.
MapAccuracy evaluate(const Scene& s, const io::PlanarPose& T_map_world, double scale) {
  const double c = std::cos(T_map_world.yaw), sn = std::sin(T_map_world.yaw);
  const auto to_map = [&](const Vector2d& p) {
    const Vector2d q = scale * p;
    return Vector2d(T_map_world.x + c * q.x() - sn * q.y(), T_map_world.y + sn * q.x() + c * q.y());
  };
  std::vector<io::MapPoint> map = s.world_points;
  for (io::MapPoint& p : map) {
    const Vector2d q = to_map(Vector2d(p.x, p.y));
    p.x = static_cast<float>(q.x());
    p.y = static_cast<float>(q.y());
  }
  std::vector<ObservingKeyframe> keyframes;
  for (size_t i = 0; i < s.T_world_keyframe.size(); ++i) {
    const io::PlanarPose& T = s.T_world_keyframe[i];
    const Vector2d p = to_map(Vector2d(T.x, T.y));
    keyframes.push_back({static_cast<int64_t>(i), {p.x(), p.y(), T.yaw + T_map_world.yaw}, T});
  }
  return evaluate_map_accuracy(s.surveyed, keyframes, map, kBev);
}

TEST(MapAccuracy, AMapExactUpToARigidMotionHasZeroError) {
  const MapAccuracy a = evaluate(scene(), {12.0, -7.0, 0.6}, 1.0);
  ASSERT_EQ(a.points.size(), 5u);
  for (const SurveyedPointResult& r : a.points) {
    EXPECT_TRUE(r.found) << r.point.name << ": " << r.why_not_found;
  }
  EXPECT_EQ(a.not_found, 0u);
  EXPECT_EQ(a.not_observed, 0u);
  EXPECT_EQ(a.map.pairs, 10u);
  // Zero up to the map's 5 cm point spacing: each feature is located within 2.5 cm (measured:
  // 0.0, 1.3, 2.4, 2.5, 2.5 cm), so a pair is off by at most 5 cm.
  EXPECT_LT(a.map.max, 0.05);
  EXPECT_LT(a.map.mae, 0.03);
  EXPECT_LT(a.pose_only.max, 1e-9);  // the keyframes are exact
}

TEST(MapAccuracy, AScaleErrorGivesThePredictedMae) {
  const Scene s = scene();
  const double scale_error = 0.02;  // 2 % too large
  const MapAccuracy a = evaluate(s, {0.0, 0.0, 0.0}, 1.0 + scale_error);
  ASSERT_EQ(a.not_found, 0u);
  // e_ij = | (1 + s)·d_ij − d_ij | = s·d_ij: the MAE is s times the mean pair distance.
  double sum = 0.0;
  int pairs = 0;
  for (size_t i = 0; i < s.surveyed.size(); ++i) {
    for (size_t j = i + 1; j < s.surveyed.size(); ++j) {
      sum += (s.surveyed[i].world - s.surveyed[j].world).norm();
      ++pairs;
    }
  }
  const double predicted = scale_error * sum / pairs;  // 0.02 × 20.2 m ≈ 0.40 m
  EXPECT_NEAR(a.map.mae, predicted, 0.02);
  // The pose-only variant sees the scale only through the keyframes' positions: the offsets
  // from a keyframe to its points are the true ones.
  EXPECT_EQ(a.pose_only.pairs, 10u);
  EXPECT_GT(a.pose_only.mae, 0.0);
}

TEST(MapAccuracy, AMissingCornerIsNotFoundAndAnUnseenPointNotObserved) {
  Scene s = scene(/*drop_l_corner=*/true);
  s.surveyed.push_back({"far", 2, "slot_corner", {100.0, 50.0}});  // no keyframe sees it
  const MapAccuracy a = evaluate(s, {0.0, 0.0, 0.0}, 1.0);
  ASSERT_EQ(a.points.size(), 6u);
  EXPECT_FALSE(a.points[1].found);
  EXPECT_THAT(a.points[1].why_not_found, ::testing::HasSubstr("no point of its class"));
  EXPECT_FALSE(a.points[5].observed);
  EXPECT_EQ(a.points[5].why_not_found, "not observed");
  EXPECT_EQ(a.not_found, 1u);
  EXPECT_EQ(a.not_observed, 1u);
  EXPECT_EQ(a.map.pairs, 6u);        // 4 found points
  EXPECT_EQ(a.pose_only.pairs, 10u);  // 5 observed points
  EXPECT_LT(a.map.max, 0.05);
}

TEST(MapAccuracy, SurveyedPointsFileErrorsNameTheLine) {
  const std::string path = ::testing::TempDir() + "surveyed_bad.csv";
  std::ofstream(path) << "name,class_id,type,x_m,y_m\nA,2,slot_corner,1.0,2.0\nB,2,slot_corner,x\n";
  try {
    read_surveyed_points(path);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("surveyed_bad.csv:3"));
  }
}

}  // namespace
}  // namespace avm::eval
