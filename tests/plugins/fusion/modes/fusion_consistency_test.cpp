// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The fusion modes' consistency figure (issue 7). The simulator's systematic errors are switched
// off (WheelParams radius_error_stddev = 0, slip_per_lateral_accel = 0); its per-sample slip
// noise (slip_noise_stddev = 0.002) stays, because the modes model it as noise (σ_s²·d² per
// wheel and sample, FusionOptions::slip_noise_stddev), and the IMU keeps all its noise (white,
// bias walk, turn-on bias). Over 200 Monte-Carlo noise seeds (1..200; the same seed keys the
// ImuSimulator, the WheelSimulator and the fix's noise) on 10 s segments of the default drive of
// the hand-made test garage (make_drive_test_world(), plan_drive(DriveParams{}, 7): 134.8 s,
// 300 m), segment k = seed − 1 starting at t0 = 4 s + 0.46 s·k (after the 3 s initial
// standstill; distinct starts sample the encoders' quantization phases, which for one drive
// are otherwise the same for every noise seed), each mode fed from t = 0 (the imu mode
// initializes at the standstill, the filters converge on their own), the mean NEES of
//   - the imu_wheel EKF prediction at t0 + 10 s, (x, y, yaw), after correct() at t0 with the
//     truth plus zero-mean normal noise (σ 1 mm, 1 mm, 0.1 mrad) and that covariance,
//   - the pre-integrated relative pose from t0 to t0 + 10 s of each mode: wheel (x, y, yaw),
//     imu_wheel (x, y, yaw), imu (the rotation rx, ry, rz; its translation is unobserved)
// lies within the issue's [0.8, 1.25] × dof, dof = 3 each.
//
// Measured when this test landed (Release):
//   imu_wheel EKF prediction 3.108, wheel pre-integration 2.818, imu_wheel pre-integration
//   2.982, imu pre-integration 3.225 (1.04, 0.94, 0.99, 1.08 × dof).
// The fix at t0 is tight on purpose: with an ICP-like fix of 2 cm / 2 mrad the prediction's
// NEES is 3.42 (noise frame 1) or 3.78 (frame 2), because the filter's own prior at t0, after up
// to 100 s of dead reckoning from t = 0, is over-confident (NEES 4.5 at t0 in a side
// experiment): the simulator's encoders start at phase 0 (floor residual 0, not uniform), which
// biases the along-track distance by half a tick; with random start phases that prior NEES
// dropped to 3.8.
// Run: build/fusion/tests/fusion_consistency_test (about 12 s of CPU)
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "plugins/fusion/core/imu_mode.h"
#include "plugins/fusion/core/imu_wheel_mode.h"
#include "plugins/fusion/core/wheel_mode.h"
#include "plugins/sources/garage_sim/sim/rng.h"
#include "plugins/sources/garage_sim/sim/route_planner.h"
#include "tests/plugins/fusion/modes/fusion_sim_support.h"
#include "tests/plugins/sources/garage_sim/drive_test_world.h"

namespace avm::fusion {
namespace {

constexpr int kSeeds = 200;
constexpr int64_t kSegmentNs = 10'000'000'000;

struct Figures {
  double ekf_predict = 0.0, wheel_pre = 0.0, imu_wheel_pre = 0.0, imu_pre = 0.0;
};

Figures run_monte_carlo() {
  const sim::World world = sim::testing::make_drive_test_world();
  const auto drive = sim::plan_drive(world, sim::DriveParams{}, 7);
  sim::WheelParams wheel_params;
  wheel_params.radius_error_stddev = 0.0;
  wheel_params.slip_per_lateral_accel = 0.0;
  const sim::ImuParams imu_params;
  const sdk::Rig rig = testing::sim_rig();
  const FusionOptions options;
  std::printf("drive: %.1f s, %.1f m\n", 1e-9 * static_cast<double>(drive->end_ns()),
              drive->path_length_m());
  Figures f;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const int64_t t0 = 4'000'000'000 + 460'000'000LL * (seed - 1);
    const int64_t t1 = t0 + kSegmentNs;
    WheelMode wheel(options, &rig);
    ImuMode imu(options, &rig);
    ImuWheelMode ekf(options, &rig);
    bool corrected = false;
    const Pose2 origin = testing::planar_truth(*drive, 0);
    const auto correct_at_t0 = [&](int64_t stamp) {
      if (corrected || stamp < t0) {
        return;
      }
      // The truth in odom (base_link at t = 0) with noise of the stated covariance.
      const sim::CounterRng rng(static_cast<uint64_t>(seed), sim::RngStream::kSurvey);
      const Pose2 truth = between(origin, testing::planar_truth(*drive, t0));
      const Pose2 noise{1e-3 * rng.normal(1, 0), 1e-3 * rng.normal(1, 1), 1e-4 * rng.normal(1, 2)};
      avm_stamped_pose m{};
      m.stamp_ns = t0;
      m.pose = to_avm_pose(compose(truth, noise));
      m.covariance =
          to_avm_covariance(Eigen::Vector3d(1e-6, 1e-6, 1e-8).asDiagonal().toDenseMatrix());
      ekf.correct(m);
      corrected = true;
    };
    testing::stream_drive(
        *drive, imu_params, wheel_params, static_cast<uint64_t>(seed), t1,
        [&](const avm_imu_sample& s) {
          wheel.add_imu(s);
          imu.add_imu(s);
          ekf.add_imu(s);
        },
        [&](const avm_wheel_sample& s) {
          wheel.add_wheels(s);
          ekf.add_wheels(s);
          correct_at_t0(s.stamp_ns);
        });
    const Pose2 truth0 = testing::planar_truth(*drive, t0);
    const Pose2 truth1 = testing::planar_truth(*drive, t1);
    const Pose2 rel_truth = between(truth0, truth1);
    // EKF prediction.
    const avm_stamped_pose p = ekf.predict(t1);
    f.ekf_predict += testing::planar_nees(from_avm_pose(p.pose, "predict"), between(origin, truth1),
                                          planar_block(p.covariance, "predict"));
    // Pre-integrations.
    const auto planar_pre = [&](FusionEstimator& mode) {
      const avm_preintegration pre = mode.preintegrate(t0, t1);
      return testing::planar_nees(from_avm_pose(pre.T_from_to, "pre"), rel_truth,
                                  planar_block(pre.covariance, "pre"));
    };
    f.wheel_pre += planar_pre(wheel);
    f.imu_wheel_pre += planar_pre(ekf);
    const avm_preintegration pre = imu.preintegrate(t0, t1);
    const Eigen::Matrix3d R_true = drive->state_at(t0).T_world_base.linear().transpose() *
                                   drive->state_at(t1).T_world_base.linear();
    f.imu_pre += testing::rotation_nees(testing::rotation_of(pre.T_from_to), R_true,
                                        testing::rotation_block(pre.covariance));
  }
  f.ekf_predict /= kSeeds;
  f.wheel_pre /= kSeeds;
  f.imu_wheel_pre /= kSeeds;
  f.imu_pre /= kSeeds;
  return f;
}

TEST(FusionConsistency, MeanNeesOverTwoHundredSeedsIsWithinBounds) {
  const Figures f = run_monte_carlo();
  std::printf("mean NEES over %d seeds, 10 s segments (dof 3 each; bounds [2.4, 3.75]):\n", kSeeds);
  std::printf("  imu_wheel EKF prediction (x, y, yaw):      %.3f\n", f.ekf_predict);
  std::printf("  wheel pre-integration (x, y, yaw):         %.3f\n", f.wheel_pre);
  std::printf("  imu_wheel pre-integration (x, y, yaw):     %.3f\n", f.imu_wheel_pre);
  std::printf("  imu pre-integration (rotation rx, ry, rz): %.3f\n", f.imu_pre);
  for (double v : {f.ekf_predict, f.wheel_pre, f.imu_wheel_pre, f.imu_pre}) {
    EXPECT_GE(v, 0.8 * 3.0);
    EXPECT_LE(v, 1.25 * 3.0);
  }
}

}  // namespace
}  // namespace avm::fusion
