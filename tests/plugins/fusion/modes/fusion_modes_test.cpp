// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The fusion modes (plugins/fusion/core) on synthetic, noise-free kinematics (a straight line, a
// constant turn, reversing), the imu mode's standstill initialization on the simulator's noisy
// IMU at rest, the slip flag, every bad input and the rig checks, the last through the three
// plugins created from the build tree's registry.
// Run: build/fusion/tests/fusion_modes_test
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "avm/sdk/sdk.h"
#include "framework/plugin/plugin_registry.h"
#include "plugins/fusion/core/imu_mode.h"
#include "plugins/fusion/core/imu_wheel_mode.h"
#include "plugins/fusion/core/wheel_mode.h"
#include "tests/plugins/fusion/modes/fusion_sim_support.h"
#include "tests/plugins/sources/garage_sim/static_trajectory.h"
#include "tests/support/build_tree_registry.h"

namespace avm::fusion {
namespace {

using testing::sim_rig;

// Speed [m/s] and yaw rate [rad/s] of base_link at t [s].
using MotionFn = std::function<Eigen::Vector2d(double)>;

struct Feed {
  double gyro_bias_z = 0.0;        // [rad/s] in base_link
  double right_wheel_scale = 1.0;  // > 1: the right rear wheel spins (slip)
  bool imu = true, wheels = true;
  double gyro_scale = 1.0;  // 0: the gyro sees no rotation
};

// Integrates the motion at 1 ms, feeds 200 Hz IMU and 50 Hz wheel samples of the simulator's car
// to every mode (IMU first at equal stamps), returns the true T_odom_base at t_end.
Pose2 drive(const std::vector<FusionEstimator*>& modes, double t_end_s, const MotionFn& motion,
            const Feed& feed = {}) {
  const sdk::Rig rig = sim_rig();
  const Eigen::Matrix3d R_imu_base = testing::sim_T_base_imu().linear().transpose();
  const double m = 2.0 * M_PI * rig.wheels->radii_m[2] / rig.wheels->ticks_per_revolution;
  const double track = rig.wheels->rear_track_m;
  Pose2 pose;
  double s_left = 0.0, s_right = 0.0;
  const int64_t end_ms = std::llround(t_end_s * 1000.0);
  for (int64_t ms = 0; ms <= end_ms; ++ms) {
    const double t = 1e-3 * static_cast<double>(ms);
    const Eigen::Vector2d vw = motion(t);
    const int64_t stamp = ms * 1'000'000;
    if (ms % 5 == 0 && feed.imu) {
      avm_imu_sample s{};
      s.stamp_ns = stamp;
      const Eigen::Vector3d w = R_imu_base * Eigen::Vector3d(0, 0, feed.gyro_scale * vw[1]) +
                                R_imu_base * Eigen::Vector3d(0, 0, feed.gyro_bias_z);
      const Eigen::Vector3d f = R_imu_base * Eigen::Vector3d(0.0, vw[0] * vw[1], 9.81);
      for (int i = 0; i < 3; ++i) {
        s.gyro[i] = w[i];
        s.accel[i] = f[i];
      }
      for (FusionEstimator* mode : modes) {
        mode->add_imu(s);
      }
    }
    if (ms % 20 == 0 && feed.wheels) {
      avm_wheel_sample s{};
      s.stamp_ns = stamp;
      s.ticks[2] = static_cast<int64_t>(std::floor(s_left / m));
      s.ticks[3] = static_cast<int64_t>(std::floor(s_right * feed.right_wheel_scale / m));
      s.ticks[0] = s.ticks[2];
      s.ticks[1] = s.ticks[3];
      s.valid_mask = 0xF;
      for (FusionEstimator* mode : modes) {
        mode->add_wheels(s);
      }
    }
    if (ms == end_ms) {
      break;
    }
    // Exact arc over the next millisecond.
    const double dt = 1e-3, ds = vw[0] * dt, dth = vw[1] * dt;
    pose.x += ds * std::cos(pose.yaw + 0.5 * dth);
    pose.y += ds * std::sin(pose.yaw + 0.5 * dth);
    pose.yaw += dth;
    s_left += (vw[0] - 0.5 * track * vw[1]) * dt;
    s_right += (vw[0] + 0.5 * track * vw[1]) * dt;
  }
  return pose;
}

// Standing for 3 s, then the motion.
MotionFn after_standstill(double v, double w) {
  return [v, w](double t) { return t < 3.0 ? Eigen::Vector2d(0, 0) : Eigen::Vector2d(v, w); };
}

void expect_pose_near(FusionEstimator& mode, int64_t t, const Pose2& truth, double tol_xy,
                      double tol_yaw) {
  const avm_stamped_pose p = mode.predict(t);
  const Pose2 e = from_avm_pose(p.pose, "test");
  EXPECT_NEAR(e.x, truth.x, tol_xy);
  EXPECT_NEAR(e.y, truth.y, tol_xy);
  EXPECT_NEAR(wrap_angle(e.yaw - truth.yaw), 0.0, tol_yaw);
  // The error is inside 4σ of the mode's own covariance (planar block), z/rx/ry fixed.
  const Eigen::Matrix3d P = planar_block(p.covariance, "test");
  EXPECT_LT(testing::planar_nees(e, truth, P), 16.0);
  EXPECT_DOUBLE_EQ(p.covariance.m[2 * 6 + 2], kFixedZVariance);
  EXPECT_DOUBLE_EQ(p.covariance.m[3 * 6 + 3], kFixedTiltVariance);
}

TEST(FusionModes, StraightLine) {
  const sdk::Rig rig = sim_rig();
  WheelMode wheel(FusionOptions{}, &rig);
  ImuWheelMode ekf(FusionOptions{}, &rig);
  const Pose2 truth = drive({&wheel, &ekf}, 13.0, after_standstill(2.0, 0.0));
  EXPECT_NEAR(truth.x, 20.0, 1e-9);
  // One tick is 2.03 cm; noise-free data leave only quantization.
  expect_pose_near(wheel, 13'000'000'000, truth, 0.03, 1e-9);
  expect_pose_near(ekf, 13'000'000'000, truth, 0.03, 1e-3);
  EXPECT_NEAR(wheel.state().speed_mps, 2.0, 0.15);
  EXPECT_NEAR(ekf.state().speed_mps, 2.0, 0.05);
}

TEST(FusionModes, ConstantTurn) {
  const sdk::Rig rig = sim_rig();
  WheelMode wheel(FusionOptions{}, &rig);
  ImuWheelMode ekf(FusionOptions{}, &rig);
  const Pose2 truth = drive({&wheel, &ekf}, 13.0, after_standstill(2.0, 0.2));
  // A 10 m radius over 2 rad: the analytic arc.
  EXPECT_NEAR(truth.x, 10.0 * std::sin(2.0), 1e-6);
  EXPECT_NEAR(truth.y, 10.0 * (1.0 - std::cos(2.0)), 1e-6);
  expect_pose_near(wheel, 13'000'000'000, truth, 0.2, 0.02);
  expect_pose_near(ekf, 13'000'000'000, truth, 0.05, 0.005);
  EXPECT_NEAR(ekf.state().yaw_rate_radps, 0.2, 1e-3);
  // The pre-integrated arc over the turn's second half.
  const avm_preintegration pre = ekf.preintegrate(8'000'000'000, 13'000'000'000);
  const Pose2 d = from_avm_pose(pre.T_from_to, "test");
  EXPECT_NEAR(d.yaw, 1.0, 0.005);
  EXPECT_NEAR(std::hypot(d.x, d.y), 2.0 * 10.0 * std::sin(0.5), 0.05);
  EXPECT_EQ(pre.observed, AVM_PREINTEGRATION_TRANSLATION | AVM_PREINTEGRATION_ROTATION);
  EXPECT_LT(pre.dR_dgyro_bias[8], 0.0);
  EXPECT_GT(pre.dR_dgyro_bias[8], -5.0);
}

TEST(FusionModes, Reverse) {
  const sdk::Rig rig = sim_rig();
  WheelMode wheel(FusionOptions{}, &rig);
  ImuWheelMode ekf(FusionOptions{}, &rig);
  const Pose2 truth = drive({&wheel, &ekf}, 8.0, after_standstill(-1.5, 0.1));
  EXPECT_LT(truth.x, -7.0);
  expect_pose_near(wheel, 8'000'000'000, truth, 0.1, 0.02);
  expect_pose_near(ekf, 8'000'000'000, truth, 0.05, 0.005);
  EXPECT_LT(wheel.state().speed_mps, -1.3);
  EXPECT_LT(ekf.state().speed_mps, -1.3);
  const avm_preintegration pre = wheel.preintegrate(4'000'000'000, 8'000'000'000);
  EXPECT_LT(from_avm_pose(pre.T_from_to, "test").x, -5.5);
}

TEST(FusionModes, ImuModeEstimatesTheGyroBiasAtStandstill) {
  // The simulator's IMU (BMI088-class noise, turn-on bias, seed 3) at rest through the rotated
  // T_base_imu; bias σ after 2 s: 2.4e-4/√2 = 1.7e-4 rad/s per axis.
  const sim::testing::StaticTrajectory still(5'000'000'000, 0.0, 0.0, 0.0);
  const Eigen::Isometry3d T_base_imu = testing::sim_T_base_imu();
  sim::ImuSimulator imu_sim(still, T_base_imu, sim::ImuParams{}, 3);
  const sdk::Rig rig = sim_rig();
  ImuMode imu(FusionOptions{}, &rig);
  avm_imu_sample s{};
  while (imu_sim.next(&s)) {
    imu.add_imu(s);
    if (s.stamp_ns == 1'500'000'000) {
      EXPECT_EQ(imu.state().initialized, 0);
    }
  }
  const avm_fusion_state st = imu.state();
  EXPECT_EQ(st.initialized, 1);
  EXPECT_TRUE(st.flags & AVM_FUSION_STANDSTILL);
  const Eigen::Vector3d truth = T_base_imu.linear() * imu_sim.gyro_bias();
  ASSERT_GT(truth.norm(), 2e-3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(st.gyro_bias[i], truth[i], 7e-4) << "axis " << i;
  }
  // Standing still, the pose stays at the origin; roll and pitch are those of gravity: level,
  // up to the accelerometer's turn-on bias (0.05 m/s² ≈ 5 mrad).
  const avm_stamped_pose p = imu.predict(5'000'000'000);
  EXPECT_NEAR(p.pose.translation[0], 0.0, 0.05);  // strapdown over 3 s: white noise only
  EXPECT_GT(p.pose.rotation_xyzw[3], std::cos(0.5 * 0.02));
}

TEST(FusionModes, ImuModeWithoutStandstillInitializesAfterTheTimeout) {
  const sdk::Rig rig = sim_rig();
  std::string warning;
  FusionOptions o;
  o.init_timeout_s = 6.0;
  ImuMode imu(o, &rig, [&](const std::string& m) { warning = m; });
  drive({&imu}, 5.9, [](double t) { return Eigen::Vector2d(3.0, 0.3 * std::sin(2.0 * t)); },
        {0.004, 1.0, true, false});
  EXPECT_EQ(imu.state().initialized, 0);
  try {
    imu.preintegrate(1'000'000'000, 2'000'000'000);
    ADD_FAILURE() << "pre-integrated without a bias estimate";
  } catch (const sdk::Error& e) {
    EXPECT_EQ(e.status(), AVM_ERROR_RUNTIME);
    EXPECT_NE(std::string(e.what()).find("not initialized yet"), std::string::npos) << e.what();
  }
  ImuMode again(o, &rig, [&](const std::string& m) { warning = m; });
  drive({&again}, 7.0, [](double t) { return Eigen::Vector2d(3.0, 0.3 * std::sin(2.0 * t)); },
        {0.004, 1.0, true, false});
  EXPECT_EQ(again.state().initialized, 1);
  EXPECT_EQ(again.state().gyro_bias[2], 0.0);
  EXPECT_NE(warning.find("init_timeout_s"), std::string::npos) << warning;
  EXPECT_NE(warning.find("zero gyro bias"), std::string::npos) << warning;
}

TEST(FusionModes, ImuWheelLearnsTheBiasAtStandstill) {
  const sdk::Rig rig = sim_rig();
  ImuWheelMode ekf(FusionOptions{}, &rig);
  drive({&ekf}, 3.0, after_standstill(0, 0), {0.006});
  EXPECT_NEAR(ekf.state().gyro_bias[2], 0.006, 1e-4);
  EXPECT_TRUE(ekf.state().flags & AVM_FUSION_STANDSTILL);
}

// The simulator's rear wheels have radius errors of 0.5 % (wheel_radius_error): here the right
// wheel reads 0.5 % long, a false yaw rate of 0.005·v/t_r (6 mrad/s at 2–3 m/s), under the
// slip gate. After the standstill has pinned the gyro bias, the EKF learns the scales from the
// gyro while the speed varies; with the scales fixed (wheel_scale_stddev 0, the old filter) the
// wheels' false yaw rate pulls the bias estimate and the heading drifts.
TEST(FusionModes, ImuWheelLearnsTheRearWheelScaleErrorFromTheGyro) {
  const sdk::Rig rig = sim_rig();
  FusionOptions fixed;
  fixed.wheel_scale_stddev = 0.0;
  ImuWheelMode learning(FusionOptions{}, &rig), old(fixed, &rig);
  Feed feed;
  feed.gyro_bias_z = 0.005;
  feed.right_wheel_scale = 1.005;
  const MotionFn motion = [](double t) {
    return t < 3.0 ? Eigen::Vector2d(0, 0)
                   : Eigen::Vector2d(2.5 + std::sin(0.3 * t), 0.15 * std::sin(0.1 * t));
  };
  const Pose2 truth = drive({&learning, &old}, 120.0, motion, feed);
  const auto yaw_error = [&](FusionEstimator& m) {
    return std::abs(wrap_angle(from_avm_pose(m.predict(120'000'000'000).pose, "t").yaw -
                               truth.yaw));
  };
  // Measured (build/release/tests/fusion_modes_test, noise-free feed, wheel_scale_stddev
  // 0.002): yaw error 0.0037 rad learning, 0.748 rad with the scales fixed (its bias estimate
  // pulled to -0.0018 rad/s); position error 0.230 m after about 300 m; bias 0.005048 rad/s.
  EXPECT_LT(yaw_error(learning), 0.0055);
  EXPECT_GT(yaw_error(old), 0.3);
  EXPECT_NEAR(learning.state().gyro_bias[2], 0.005, 1e-4);
  expect_pose_near(learning, 120'000'000'000, truth, 0.33, 0.0055);
}

TEST(FusionModes, SlipIsFlaggedWhenWheelAndGyroYawRatesDisagree) {
  const sdk::Rig rig = sim_rig();
  {
    WheelMode wheel(FusionOptions{}, &rig);
    ImuWheelMode ekf(FusionOptions{}, &rig);
    drive({&wheel, &ekf}, 6.0, after_standstill(2.0, 0.2));
    EXPECT_FALSE(wheel.state().flags & AVM_FUSION_SLIP);
    EXPECT_FALSE(ekf.state().flags & AVM_FUSION_SLIP);
  }
  // The right rear wheel spins 10 % faster on a straight line: 0.125 rad/s of false yaw rate.
  WheelMode wheel(FusionOptions{}, &rig);
  ImuWheelMode ekf(FusionOptions{}, &rig);
  Feed spin;
  spin.right_wheel_scale = 1.1;
  const Pose2 truth = drive({&wheel, &ekf}, 6.0, after_standstill(2.0, 0.0), spin);
  EXPECT_TRUE(wheel.state().flags & AVM_FUSION_SLIP);
  EXPECT_TRUE(ekf.state().flags & AVM_FUSION_SLIP);
  // The EKF skipped the slipping wheels: its yaw follows the gyro, the wheel mode's does not.
  EXPECT_NEAR(from_avm_pose(ekf.predict(6'000'000'000).pose, "t").yaw, truth.yaw, 0.02);
  EXPECT_GT(std::abs(from_avm_pose(wheel.predict(6'000'000'000).pose, "t").yaw), 0.2);
  // Without IMU samples the wheel mode cannot tell.
  WheelMode alone(FusionOptions{}, &rig);
  spin.imu = false;
  drive({&alone}, 6.0, after_standstill(2.0, 0.0), spin);
  EXPECT_FALSE(alone.state().flags & AVM_FUSION_SLIP);
}

// Every mode's outputs for one input: predictions (newest and 0.3 s back) and a pre-integration.
std::vector<double> outputs(FusionEstimator& m, int64_t t) {
  std::vector<double> out;
  for (int64_t stamp : {t, t - 300'000'000}) {
    const avm_stamped_pose p = m.predict(stamp);
    out.insert(out.end(), p.pose.translation, p.pose.translation + 3);
    out.insert(out.end(), p.pose.rotation_xyzw, p.pose.rotation_xyzw + 4);
    out.insert(out.end(), p.covariance.m, p.covariance.m + 36);
  }
  const avm_preintegration pre = m.preintegrate(t - 2'000'000'000, t);
  out.insert(out.end(), pre.covariance.m, pre.covariance.m + 36);
  out.insert(out.end(), pre.T_from_to.translation, pre.T_from_to.translation + 3);
  return out;
}

TEST(FusionModes, IdenticalInputGivesIdenticalOutputWhateverTheArrivalOrder) {
  const sdk::Rig rig = sim_rig();
  const MotionFn motion = after_standstill(2.5, 0.15);
  WheelMode wheel_a(FusionOptions{}, &rig), wheel_b(FusionOptions{}, &rig);
  ImuMode imu_a(FusionOptions{}, &rig), imu_b(FusionOptions{}, &rig);
  ImuWheelMode ekf_a(FusionOptions{}, &rig), ekf_b(FusionOptions{}, &rig);
  drive({&wheel_a, &imu_a, &ekf_a}, 8.0, motion);
  // The same samples, the wheels' arriving 0.1 s behind the IMU's (a slower source queue): the
  // modes replay them in stamp order, bit for bit.
  struct Delayed final : FusionEstimator {
    std::vector<FusionEstimator*> modes;
    std::vector<avm_wheel_sample> queue;
    uint32_t required_sensors() const override { return 0; }
    void add_imu(const avm_imu_sample& s) override {
      while (!queue.empty() && queue.front().stamp_ns <= s.stamp_ns - 100'000'000) {
        for (FusionEstimator* m : modes) m->add_wheels(queue.front());
        queue.erase(queue.begin());
      }
      for (FusionEstimator* m : modes) m->add_imu(s);
    }
    void add_wheels(const avm_wheel_sample& s) override { queue.push_back(s); }
    avm_stamped_pose predict(int64_t) override { return {}; }
    void correct(const avm_stamped_pose&) override {}
    avm_preintegration preintegrate(int64_t, int64_t) override { return {}; }
    avm_fusion_state state() const override { return {}; }
  } delayed;
  delayed.modes = {&wheel_b, &imu_b, &ekf_b};
  drive({&delayed}, 8.0, motion);
  for (const avm_wheel_sample& s : delayed.queue) {
    for (FusionEstimator* m : delayed.modes) m->add_wheels(s);
  }
  EXPECT_EQ(outputs(wheel_a, 8'000'000'000), outputs(wheel_b, 8'000'000'000));
  EXPECT_EQ(outputs(imu_a, 8'000'000'000), outputs(imu_b, 8'000'000'000));
  EXPECT_EQ(outputs(ekf_a, 8'000'000'000), outputs(ekf_b, 8'000'000'000));
  // A prediction at an older stamp equals the one made when it was the newest.
  ImuWheelMode ekf_c(FusionOptions{}, &rig);
  drive({&ekf_c}, 7.0, motion);
  const avm_stamped_pose then = ekf_c.predict(7'000'000'000);
  const avm_stamped_pose now = ekf_a.predict(7'000'000'000);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(then.pose.translation[i], now.pose.translation[i]);
  }
}

template <typename Fn>
std::string error_of(Fn fn) {
  try {
    fn();
  } catch (const sdk::Error& e) {
    EXPECT_EQ(e.status(), AVM_ERROR_INVALID_ARGUMENT) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

void expect_contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

TEST(FusionModes, BadInputIsRefusedWithTheSensorAndStamps) {
  const sdk::Rig rig = sim_rig();
  FusionOptions o;
  o.history_s = 30.0;
  ImuWheelMode ekf(o, &rig);
  drive({&ekf}, 40.0, after_standstill(1.0, 0.0));
  avm_imu_sample imu{};
  imu.stamp_ns = 39'000'000'000;
  std::string m = error_of([&] { ekf.add_imu(imu); });
  expect_contains(m, "imu_wheel");
  expect_contains(m,
                  "imu sample at 39000000000 ns is older than the previous imu sample at "
                  "40000000000 ns");
  avm_wheel_sample w{};
  w.stamp_ns = 40'000'000'000;
  w.valid_mask = 0xF;
  expect_contains(error_of([&] { ekf.add_wheels(w); }),
                  "wheels sample at 40000000000 ns is a duplicate of the previous wheels sample");
  imu.stamp_ns = 41'000'000'000;
  imu.gyro[1] = std::nan("");
  expect_contains(error_of([&] { ekf.add_imu(imu); }), "non-finite");
  w.stamp_ns = 41'000'000'000;
  w.valid_mask = 0x1F;
  expect_contains(error_of([&] { ekf.add_wheels(w); }), "valid_mask");
  expect_contains(error_of([&] { ekf.preintegrate(2'000'000'000, 5'000'000'000); }),
                  "outside the samples held");
  expect_contains(error_of([&] { ekf.preintegrate(35'000'000'000, 35'000'000'000); }),
                  "from must be < to");
  expect_contains(error_of([&] { ekf.preintegrate(35'000'000'000, 45'000'000'000); }),
                  "outside the samples held");
  avm_stamped_pose c = ekf.predict(38'000'000'000);
  c.pose.rotation_xyzw[3] = 2.0;
  expect_contains(error_of([&] { ekf.correct(c); }), "norm");
  c = ekf.predict(38'000'000'000);
  c.covariance.m[0] = -1.0;
  expect_contains(error_of([&] { ekf.correct(c); }), "positive definite");
  c = ekf.predict(38'000'000'000);
  ekf.correct(c);
  expect_contains(error_of([&] { ekf.predict(37'000'000'000); }),
                  "predict at 37000000000 ns is before the last correction at 38000000000 ns");
  // The samples after a late correction were replayed: the prediction still moves on.
  EXPECT_GT(from_avm_pose(ekf.predict(40'000'000'000).pose, "t").x,
            from_avm_pose(c.pose, "t").x + 1.9);
}

TEST(FusionModes, CorrectionsResetTheWheelAndImuModes) {
  const sdk::Rig rig = sim_rig();
  WheelMode wheel(FusionOptions{}, &rig);
  ImuMode imu(FusionOptions{}, &rig);
  const MotionFn motion = after_standstill(2.0, 0.0);
  drive({&wheel, &imu}, 6.0, motion);
  // Two corrections 1 s apart on the truth give the imu mode its speed (2 m/s).
  for (const auto& [t, x] :
       {std::pair<int64_t, double>{5'000'000'000, 4.0}, {6'000'000'000, 6.0}}) {
    avm_stamped_pose c{};
    c.stamp_ns = t;
    c.pose = to_avm_pose(Pose2{x, 1.0, 0.0});
    c.covariance = to_avm_covariance(Eigen::Vector3d(1e-4, 1e-4, 1e-6).asDiagonal());
    wheel.correct(c);
    imu.correct(c);
  }
  EXPECT_NEAR(imu.state().speed_mps, 2.0, 1e-6);
  const Pose2 w = from_avm_pose(wheel.predict(6'000'000'000).pose, "t");
  EXPECT_NEAR(w.x, 6.0, 1e-9);
  EXPECT_NEAR(w.y, 1.0, 1e-9);
  // 0.5 s later: 1 m further along x by both.
  EXPECT_NEAR(from_avm_pose(wheel.predict(6'500'000'000).pose, "t").x, 7.0, 0.05);
  EXPECT_NEAR(from_avm_pose(imu.predict(6'500'000'000).pose, "t").x, 7.0, 0.01);
  const avm_preintegration pre = imu.preintegrate(4'000'000'000, 6'000'000'000);
  EXPECT_EQ(pre.observed, AVM_PREINTEGRATION_ROTATION);
  EXPECT_EQ(pre.covariance.m[0], kUnobservedVariance);
  EXPECT_NEAR(pre.dR_dgyro_bias[8], -2.0, 1e-3);  // −Δt for pure gyro integration
}

TEST(FusionModes, ACorrectionAheadOfTheSamplesSurvivesTheirArrival) {
  const sdk::Rig rig = sim_rig();
  WheelMode wheel(FusionOptions{}, &rig);
  ImuWheelMode early(FusionOptions{}, &rig), late(FusionOptions{}, &rig);
  const Eigen::Vector3d f =
      testing::sim_T_base_imu().linear().transpose() * Eigen::Vector3d(0, 0, 9.81);
  const auto samples = [&](int k0, int k1, const std::vector<FusionEstimator*>& modes) {
    for (int k = k0; k <= k1; ++k) {  // 1 m/s: ~0.99 ticks per 20 ms
      avm_wheel_sample w{};
      w.stamp_ns = k * 20'000'000LL;
      w.ticks[2] = w.ticks[3] = static_cast<int64_t>(std::floor(k * 0.02 / 0.020289));
      w.valid_mask = 0xF;
      avm_imu_sample i{};
      i.stamp_ns = w.stamp_ns;
      for (int a = 0; a < 3; ++a) {
        i.accel[a] = f[a];
      }
      for (FusionEstimator* m : modes) {
        m->add_imu(i);
        m->add_wheels(w);
      }
    }
  };
  avm_stamped_pose c{};
  c.stamp_ns = 1'010'000'000;  // ahead of the newest sample (1.0 s) when `early` gets it
  c.pose = to_avm_pose(Pose2{100.0, 5.0, 0.0});
  c.covariance = to_avm_covariance(Eigen::Vector3d(1e-6, 1e-6, 1e-8).asDiagonal());
  samples(0, 50, {&wheel, &early, &late});
  wheel.correct(c);
  early.correct(c);
  samples(51, 60, {&wheel, &early, &late});
  late.correct(c);  // behind the newest sample (1.2 s): replayed
  // The wheel mode resets to the fix and moves on by the wheels.
  const Pose2 p = from_avm_pose(wheel.predict(1'200'000'000).pose, "t");
  EXPECT_NEAR(p.x, 100.19, 0.05);
  EXPECT_NEAR(p.y, 5.0, 1e-3);
  // The EKF fuses it (a 99 m jump against a tight prior moves it part way) the same way
  // whichever arrived first.
  const avm_stamped_pose a = early.predict(1'200'000'000), b = late.predict(1'200'000'000);
  EXPECT_GT(a.pose.translation[0], 10.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.pose.translation[i], b.pose.translation[i]);
  }
}

avm::plugin::PluginInstance create(const std::string& name, std::shared_ptr<const sdk::Rig> rig) {
  avm::plugin::InstanceOptions o;
  o.rig = std::move(rig);
  return avm::testing::build_tree_registry().create(AVM_FAMILY_FUSION_MODE, name, sdk::ParamSet(),
                                                    o);
}

std::string create_error(const std::string& name, std::shared_ptr<const sdk::Rig> rig) {
  try {
    create(name, std::move(rig));
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << name << " was created";
  return "";
}

TEST(FusionPlugins, RefuseARigThatLacksWhatTheModeNeeds) {
  const auto full = std::make_shared<const sdk::Rig>(sim_rig());
  const auto no_imu = std::make_shared<const sdk::Rig>(sim_rig(false, true));
  const auto no_wheels = std::make_shared<const sdk::Rig>(sim_rig(true, false));
  sdk::Rig bad = sim_rig();
  bad.wheels->radii_m[2] = 0.0;
  bad.wheels->ticks_per_revolution = 0;
  const auto bad_wheels = std::make_shared<const sdk::Rig>(bad);
  for (const std::string name : {"wheel", "imu", "imu_wheel"}) {
    expect_contains(create_error(name, nullptr), "no rig was given");
  }
  expect_contains(create_error("wheel", no_wheels), "has no wheels");
  expect_contains(create_error("imu_wheel", no_wheels), "has no wheels");
  expect_contains(create_error("imu", no_imu), "has no IMU");
  expect_contains(create_error("imu_wheel", no_imu), "has no IMU");
  const std::string m = create_error("wheel", bad_wheels);
  expect_contains(m, "wheels.radii_m[2] (rear left)");
  expect_contains(m, "wheels.ticks_per_revolution = 0");
  // What each needs suffices.
  EXPECT_NO_THROW(create("wheel", no_imu));
  EXPECT_NO_THROW(create("imu", no_wheels));
  const uint32_t expected[3] = {AVM_SENSOR_WHEELS, AVM_SENSOR_IMU,
                                AVM_SENSOR_IMU | AVM_SENSOR_WHEELS};
  int i = 0;
  for (const std::string name : {"wheel", "imu", "imu_wheel"}) {
    const auto instance = create(name, full);
    const auto mode = instance.client<sdk::FusionMode, avm_fusion_mode_table>();
    EXPECT_EQ(mode.required_sensors(), expected[i++]) << name;
    avm_wheel_sample w{};
    w.valid_mask = 0xF;
    mode.add_wheels(w);
    w.stamp_ns = 20'000'000;
    w.ticks[2] = w.ticks[3] = 10;
    mode.add_wheels(w);
    // Errors cross the boundary as status + message.
    try {
      mode.add_wheels(w);
      ADD_FAILURE() << name << " took a duplicate";
    } catch (const sdk::Error& e) {
      expect_contains(e.what(), "duplicate");
    }
    EXPECT_NO_THROW(mode.state());
    EXPECT_NO_THROW(mode.predict(20'000'000));
  }
}

}  // namespace
}  // namespace avm::fusion
