// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Tracking (tracker.h) in the synthetic corridor of parallel lines only: the matcher
// (icp_line) flags every match degenerate, the lateral offset and the heading are corrected,
// and the along-line motion is the prediction's. The prediction is test_fusion_mode's wheel
// odometry, 10 % fast and turning slightly (the right wheel's ticks come faster), so that both
// the along-line error (kept) and the lateral/heading error (corrected) are visible. The gate
// test shifts one frame's points sideways, as a wrong local minimum would move a match.
#include "framework/frontend/tracker.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "framework/plugin/plugin_registry.h"
#include "framework/rig/sdk_rig.h"

namespace avm::frontend {
namespace {

const plugin::PluginRegistry& registry() {
  static const plugin::PluginRegistry r = [] {
    plugin::DiscoveryOptions o;
    o.plugin_dirs = {std::string(AVM_TEST_PLUGIN_DIR) + "/runtime", AVM_PLUGIN_OUTPUT_DIR};
    o.use_environment = o.use_executable_dir = o.use_install_prefix = false;
    o.probe_in_child = false;
    return plugin::PluginRegistry::discover(o);
  }();
  return r;
}

sdk::ParamSet wheel_mode() {
  sdk::ParamSet params;
  params.set("mode", sdk::ParamValue::Enum("wheel"));
  return params;
}

// test_fusion_mode on wheels and icp_line, with their clients (which borrow the instances).
struct Plugins {
  plugin::PluginInstance fusion_instance =
      registry().create(AVM_FAMILY_FUSION_MODE, "test_fusion_mode", wheel_mode(), {});
  plugin::PluginInstance matcher_instance =
      registry().create(AVM_FAMILY_MATCHER, "icp_line", {}, {});
  sdk::FusionMode fusion = fusion_instance.client<sdk::FusionMode, avm_fusion_mode_table>();
  sdk::Matcher matcher = matcher_instance.client<sdk::Matcher, avm_matcher_table>();
};

constexpr double kSpeed = 1.0;                                // [m/s] true, along odom x
constexpr double kPredictedScale = 1.1;                       // the wheels' speed is 10 % high
constexpr double kTrack = 1.6;                                // [m] test_fusion_mode's default
constexpr double kMetresPerTick = 2.0 * M_PI * 0.3 / 4096.0;  // its default radius and ticks

// The corridor in odom: two lane lines along x at y = ±1.5 m, a point every 2 cm.
std::vector<avm_point> frame_points(double x_true) {
  std::vector<avm_point> out;
  for (double y : {-1.5, 1.5}) {
    for (double x = -30.0; x <= 60.0; x += 0.02) {
      const double bx = x - x_true;
      if (bx < -7.0 || bx > 10.0) continue;  // the BEV footprint
      avm_point p{};
      p.x = static_cast<float>(bx);
      p.y = static_cast<float>(y);
      p.weight = 1.0f;
      p.class_id = 1;
      out.push_back(p);
    }
  }
  return out;
}

TEST(TrackerTest, ACorridorOfParallelLinesKeepsThePredictedAlongLineMotion) {
  const Plugins plugins;
  const sdk::FusionMode& fusion = plugins.fusion;
  Tracker tracker(TrackerOptions{}, &fusion, &plugins.matcher, Footprint{-7.0, 10.0, -7.0, 7.0});

  // Wheels at 50 Hz: rear left at 1.1 m/s, rear right 0.5 % faster (a false left turn).
  const double left = kSpeed * kPredictedScale, right = left * 1.005;
  const double yaw_rate = (right - left) / kTrack;
  int64_t ticks_left = 0, ticks_right = 0;
  double predicted_x = 0.0;
  int matched = 0, degenerate = 0;
  for (int k = 0; k <= 500; ++k) {  // 10 s
    const int64_t stamp = static_cast<int64_t>(k) * 20'000'000;
    ticks_left = std::llround(left * k * 0.02 / kMetresPerTick);
    ticks_right = std::llround(right * k * 0.02 / kMetresPerTick);
    fusion.add_wheels(avm_wheel_sample{stamp, {0, 0, ticks_left, ticks_right}, 0xC});
    if (k % 5 != 0 || k == 0) continue;  // frames at 10 Hz
    const double x_true = kSpeed * k * 0.02;
    const std::vector<avm_point> pts = frame_points(x_true);
    const TrackedFrame& t = tracker.track(stamp, {stamp, pts.data(), pts.size()});
    if (t.attempted) {
      matched += t.matched ? 1 : 0;
      degenerate += t.match.degenerate != 0 ? 1 : 0;
    }
    predicted_x = t.T_odom_base.translation().x();
    const double yaw = std::atan2(t.T_odom_base.linear()(1, 0), t.T_odom_base.linear()(0, 0));
    if (t.matched) {
      EXPECT_NEAR(t.T_odom_base.translation().y(), 0.0, 0.02) << "frame " << k;
      EXPECT_NEAR(yaw, 0.0, 2e-3) << "frame " << k;
    }
  }
  EXPECT_GT(matched, 90);
  EXPECT_EQ(degenerate, matched);
  // Along the lines the tracked motion is the wheels' 1.1 m/s (the truth moved 10 m); the
  // unmodelled turn (yaw_rate) bends the prediction a little, which the matches undo.
  EXPECT_NEAR(predicted_x, 10.0 * (left + right) / 2.0, 0.05);
  EXPECT_GT(yaw_rate, 0.0);
}

// One frame's points are shifted 0.5 m sideways: the match follows them with a covariance of
// about a centimetre, so its d² from the prediction is far beyond the gate and its covariance is
// inflated by exactly d² / match_gate; with the gate off nothing is inflated. (test_fusion_mode
// resets to every correction, so the poses, and with them every d², are the same both ways.)
// match_covariance_scale is 1 here except in the last part, which checks what it scales.
TEST(TrackerTest, TheGateInflatesTheCovarianceOfAMatchFarFromThePrediction) {
  struct Row {
    double d2, inflation;
    Eigen::Vector3d variances;  // eigenvalues of the match's planar covariance, ascending
    bool matched;
  };
  const auto run = [](double gate, int shifted_frame, int64_t* gated, double scale = 1.0) {
    const Plugins plugins;
    const sdk::FusionMode& fusion = plugins.fusion;
    TrackerOptions options;
    options.match_gate = gate;
    options.match_covariance_scale = scale;
    Tracker tracker(options, &fusion, &plugins.matcher, Footprint{-7.0, 10.0, -7.0, 7.0});
    std::vector<Row> rows;
    for (int k = 0; k <= 200; ++k) {  // 4 s, wheels at 50 Hz, frames at 10 Hz, true speed
      const int64_t stamp = static_cast<int64_t>(k) * 20'000'000;
      const int64_t ticks = std::llround(kSpeed * k * 0.02 / kMetresPerTick);
      fusion.add_wheels(avm_wheel_sample{stamp, {0, 0, ticks, ticks}, 0xC});
      if (k % 5 != 0 || k == 0) continue;
      std::vector<avm_point> pts = frame_points(kSpeed * k * 0.02);
      if (k == shifted_frame) {
        for (avm_point& p : pts) p.y += 0.5f;
      }
      const TrackedFrame& t = tracker.track(stamp, {stamp, pts.data(), pts.size()});
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(
          rig::planar_covariance(t.match.covariance));
      rows.push_back({t.mahalanobis2, t.match_inflation, eigen.eigenvalues(), t.matched});
    }
    *gated = tracker.stats().gated;
    return rows;
  };
  constexpr int kShifted = 150;
  constexpr size_t kRow = kShifted / 5 - 1;
  int64_t gated_on = 0, gated_off = 0;
  const std::vector<Row> on = run(300.0, kShifted, &gated_on);
  const std::vector<Row> off = run(0.0, kShifted, &gated_off);
  ASSERT_EQ(on.size(), off.size());
  ASSERT_TRUE(on[kRow].matched);
  EXPECT_GT(on[kRow].d2, 1e3);  // 0.5 m where the match claims σ ≈ 1 cm: d² 1726 measured
  EXPECT_DOUBLE_EQ(on[kRow].inflation, on[kRow].d2 / 300.0);
  EXPECT_GE(gated_on, 1);
  EXPECT_EQ(gated_off, 0);
  int inflated = 0;
  for (size_t i = 0; i < on.size(); ++i) {
    EXPECT_DOUBLE_EQ(on[i].d2, off[i].d2) << "frame " << i;
    EXPECT_EQ(off[i].inflation, 1.0) << "frame " << i;
    EXPECT_EQ(on[i].inflation > 1.0, on[i].d2 > 300.0) << "frame " << i;
    inflated += on[i].inflation > 1.0 ? 1 : 0;
  }
  EXPECT_EQ(inflated, gated_on);

  // match_covariance_scale multiplies the matcher's covariance in its measured directions before
  // the gate sees it; the corridor's unmeasured along-line direction (10⁴) stays. So the shifted
  // frame's d² falls (to 1448 from 1726 measured: here the test mode's prediction covariance,
  // not the match's, dominates S).
  int64_t gated_scaled = 0;
  const std::vector<Row> scaled = run(300.0, kShifted, &gated_scaled, 30.0);
  ASSERT_EQ(scaled.size(), on.size());
  for (size_t i = 0; i < on.size(); ++i) {
    if (!on[i].matched) continue;
    for (int k = 0; k < 3; ++k) {
      const double v = on[i].variances[k];
      const double expected = v >= kUnmeasuredMatchVariance
                                  ? v
                                  : std::min(30.0 * v, kUnmeasuredMatchVariance);
      EXPECT_NEAR(scaled[i].variances[k], expected, 1e-6 * expected) << "frame " << i;
    }
    EXPECT_NEAR(on[i].variances[2], kUnmeasuredMatchVariance, 1e-6) << "frame " << i;  // along x
  }
  EXPECT_LT(scaled[kRow].d2, 0.95 * on[kRow].d2);
}

}  // namespace
}  // namespace avm::frontend
