// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The IMU: gravity and bias at rest through a rotated, offset T_base_imu; noise-free samples
// that integrate back to the drive (strapdown over 60 s); determinism. The noise statistics
// are checked by allan_deviation_test.cpp.
// Run: build/h2/tests/garage_sim_imu_simulator_test
#include "plugins/sources/garage_sim/sim/imu_simulator.h"

#include <gtest/gtest.h>

#include <iostream>

#include "plugins/sources/garage_sim/sim/route_planner.h"
#include "tests/plugins/sources/garage_sim/drive_test_world.h"
#include "tests/plugins/sources/garage_sim/static_trajectory.h"

namespace avm::sim {
namespace {

Eigen::Isometry3d rotated_imu() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(1.5, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(1.4, 0.2, 0.5);
  return T;
}

ImuParams noise_free() {
  ImuParams p;
  p.gyroscope_noise_density = p.gyroscope_random_walk = 0.0;
  p.accelerometer_noise_density = p.accelerometer_random_walk = 0.0;
  p.gyroscope_initial_bias_stddev = p.accelerometer_initial_bias_stddev = 0.0;
  return p;
}

TEST(ImuSimulator, AtRestMeasuresGravityInTheImuFrameAndTheBias) {
  const testing::StaticTrajectory still(20'000'000'000, 5.0, 6.0, 0.7);
  const Eigen::Isometry3d T = rotated_imu();
  const Eigen::Vector3d g_imu = T.linear().transpose() * Eigen::Vector3d(0, 0, 9.81);
  ImuSimulator ideal(still, T, noise_free(), 1);
  avm_imu_sample s;
  ASSERT_TRUE(ideal.next(&s));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.accel[i], g_imu[i], 1e-12);
    EXPECT_NEAR(s.gyro[i], 0.0, 1e-15);
  }
  ImuSimulator noisy(still, T, ImuParams{}, 1);
  EXPECT_EQ(noisy.sample_count(), 4001);
  Eigen::Vector3d gyro_mean = Eigen::Vector3d::Zero(), accel_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero(), accel_bias = Eigen::Vector3d::Zero();
  int n = 0;
  int64_t last = -1;
  while (noisy.next(&s)) {
    EXPECT_EQ(s.stamp_ns, n * 5'000'000LL);
    last = s.stamp_ns;
    gyro_mean += Eigen::Vector3d(s.gyro[0], s.gyro[1], s.gyro[2]);
    accel_mean += Eigen::Vector3d(s.accel[0], s.accel[1], s.accel[2]);
    gyro_bias += noisy.gyro_bias();
    accel_bias += noisy.accel_bias();
    ++n;
  }
  EXPECT_EQ(n, 4001);
  EXPECT_EQ(last, still.end_ns());
  gyro_mean /= n;
  accel_mean /= n;
  gyro_bias /= n;
  accel_bias /= n;
  // White noise averages down to σ_c/√T: 2.4e-4/√20 = 5e-5 rad/s, 1.7e-3/√20 = 4e-4 m/s².
  EXPECT_LT((gyro_mean - gyro_bias).norm(), 2.5e-4);
  EXPECT_LT((accel_mean - g_imu - accel_bias).norm(), 2e-3);
  EXPECT_GT(gyro_bias.norm(), 1e-4) << "a turn-on bias is drawn";
}

TEST(ImuSimulator, NoiseFreeSamplesIntegrateBackToTheDrive) {
  const World w = testing::make_drive_test_world();
  const auto drive = plan_drive(w, DriveParams{}, 7);
  const Eigen::Isometry3d T_base_imu = rotated_imu();
  ImuSimulator imu(*drive, T_base_imu, noise_free(), 1);
  const Eigen::Vector3d g(0, 0, -9.81);
  const VehicleState s0 = drive->state_at(0);
  const Eigen::Isometry3d T0 = s0.T_world_base * T_base_imu;
  Eigen::Matrix3d R = T0.linear();
  Eigen::Vector3d p = T0.translation(), v = Eigen::Vector3d::Zero();
  avm_imu_sample prev, cur;
  ASSERT_TRUE(imu.next(&prev));
  double worst_angle = 0.0, worst_pos = 0.0;
  const double dt = 0.005;
  while (imu.next(&cur) && cur.stamp_ns <= 60'000'000'000LL) {
    const Eigen::Vector3d w0(prev.gyro[0], prev.gyro[1], prev.gyro[2]);
    const Eigen::Vector3d w1(cur.gyro[0], cur.gyro[1], cur.gyro[2]);
    const Eigen::Vector3d f0(prev.accel[0], prev.accel[1], prev.accel[2]);
    const Eigen::Vector3d f1(cur.accel[0], cur.accel[1], cur.accel[2]);
    // Second-order strapdown: rotation by the mean rate plus the coning correction.
    const Eigen::Vector3d phi = 0.5 * (w0 + w1) * dt + (w0.cross(w1)) * dt * dt / 12.0;
    const Eigen::Matrix3d R1 =
        R *
        Eigen::AngleAxisd(phi.norm(), phi.norm() > 0 ? phi.normalized() : Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    const Eigen::Vector3d a0 = R * f0 + g, a1 = R1 * f1 + g;
    p += v * dt + (2.0 * a0 + a1) * dt * dt / 6.0;
    v += 0.5 * (a0 + a1) * dt;
    R = R1;
    const Eigen::Isometry3d T = drive->state_at(cur.stamp_ns).T_world_base * T_base_imu;
    worst_angle = std::max(worst_angle, Eigen::AngleAxisd(T.linear().transpose() * R).angle());
    worst_pos = std::max(worst_pos, (T.translation() - p).norm());
    prev = cur;
  }
  std::cout << "60 s strapdown of noise-free samples: attitude error " << worst_angle
            << " rad, position error " << worst_pos << " m\n";
  EXPECT_LT(worst_angle, 1e-3);
  EXPECT_LT(worst_pos, 0.5);
}

TEST(ImuSimulator, IsDeterministicPerSeed) {
  const testing::StaticTrajectory still(1'000'000'000, 0, 0, 0);
  ImuSimulator a(still, rotated_imu(), ImuParams{}, 4), b(still, rotated_imu(), ImuParams{}, 4),
      c(still, rotated_imu(), ImuParams{}, 5);
  avm_imu_sample x, y, z;
  while (a.next(&x)) {
    ASSERT_TRUE(b.next(&y));
    ASSERT_TRUE(c.next(&z));
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(x.gyro[i], y.gyro[i]);
      ASSERT_EQ(x.accel[i], y.accel[i]);
      ASSERT_NE(x.gyro[i], z.gyro[i]);
    }
  }
}

TEST(ImuSimulator, ValidateNamesTheKeys) {
  ImuParams p;
  p.rate_hz = 0.0;
  p.accelerometer_random_walk = -1.0;
  const std::vector<std::string> e = validate_imu_params(p);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NE(e[0].find("imu.rate_hz"), std::string::npos);
  EXPECT_NE(e[1].find("imu.accelerometer_random_walk"), std::string::npos);
}

}  // namespace
}  // namespace avm::sim
