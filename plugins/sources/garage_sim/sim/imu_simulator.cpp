// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/imu_simulator.h"

#include <cmath>

namespace avm::sim {

std::vector<std::string> validate_imu_params(const ImuParams& p) {
  std::vector<std::string> e;
  if (!(p.rate_hz >= 10.0 && p.rate_hz <= 2000.0)) {
    e.push_back("imu.rate_hz: must be in [10, 2000]");
  }
  if (!(p.gyroscope_noise_density >= 0.0)) {
    e.push_back("imu.gyroscope_noise_density: must be ≥ 0");
  }
  if (!(p.gyroscope_random_walk >= 0.0)) {
    e.push_back("imu.gyroscope_random_walk: must be ≥ 0");
  }
  if (!(p.accelerometer_noise_density >= 0.0)) {
    e.push_back("imu.accelerometer_noise_density: must be ≥ 0");
  }
  if (!(p.accelerometer_random_walk >= 0.0)) {
    e.push_back("imu.accelerometer_random_walk: must be ≥ 0");
  }
  if (!(p.gyroscope_initial_bias_stddev >= 0.0)) {
    e.push_back("imu.gyroscope_initial_bias_stddev: must be ≥ 0");
  }
  if (!(p.accelerometer_initial_bias_stddev >= 0.0)) {
    e.push_back("imu.accelerometer_initial_bias_stddev: must be ≥ 0");
  }
  if (!(p.gravity > 9.0 && p.gravity < 10.5)) {
    e.push_back("imu.gravity: must be in (9, 10.5)");
  }
  return e;
}

avm_imu_sample ideal_imu_sample(const VehicleState& s, const Eigen::Isometry3d& T_base_imu,
                                double gravity) {
  const Eigen::Matrix3d R_imu_base = T_base_imu.linear().transpose();
  const Eigen::Vector3d& r = T_base_imu.translation();
  const Eigen::Vector3d& w = s.angular_velocity_base;
  const Eigen::Vector3d g_base =
      s.T_world_base.linear().transpose() * Eigen::Vector3d(0, 0, -gravity);
  const Eigen::Vector3d gyro = R_imu_base * w;
  const Eigen::Vector3d accel =
      R_imu_base * (s.linear_acceleration_base + s.angular_acceleration_base.cross(r) +
                    w.cross(w.cross(r)) - g_base);
  avm_imu_sample out{};
  out.stamp_ns = s.stamp_ns;
  for (int i = 0; i < 3; ++i) {
    out.gyro[i] = gyro[i];
    out.accel[i] = accel[i];
  }
  return out;
}

ImuSimulator::ImuSimulator(const Trajectory& trajectory, const Eigen::Isometry3d& T_base_imu,
                           const ImuParams& params, uint64_t seed)
    : trajectory_(trajectory),
      T_base_imu_(T_base_imu),
      params_(params),
      gyro_noise_(seed, RngStream::kGyroNoise),
      accel_noise_(seed, RngStream::kAccelNoise),
      gyro_walk_(seed, RngStream::kGyroBiasWalk),
      accel_walk_(seed, RngStream::kAccelBiasWalk) {
  gyro_white_ = params.gyroscope_noise_density * std::sqrt(params.rate_hz);
  accel_white_ = params.accelerometer_noise_density * std::sqrt(params.rate_hz);
  gyro_step_ = params.gyroscope_random_walk / std::sqrt(params.rate_hz);
  accel_step_ = params.accelerometer_random_walk / std::sqrt(params.rate_hz);
  for (int i = 0; i < 3; ++i) {
    // Lane 1 of frame 0 holds the turn-on bias; lane 0 of frame k the walk's k-th step.
    gyro_bias_[i] = params.gyroscope_initial_bias_stddev * gyro_walk_.normal(0, i, 1);
    accel_bias_[i] = params.accelerometer_initial_bias_stddev * accel_walk_.normal(0, i, 1);
  }
}

int64_t ImuSimulator::sample_count() const {
  return static_cast<int64_t>(std::floor(
             static_cast<double>(trajectory_.end_ns()) * 1e-9 * params_.rate_hz + 1e-9)) +
         1;
}

bool ImuSimulator::next(avm_imu_sample* out) {
  const int64_t stamp = std::llround(static_cast<double>(index_) * 1e9 / params_.rate_hz);
  if (stamp > trajectory_.end_ns()) {
    return false;
  }
  const uint64_t k = static_cast<uint64_t>(index_);
  if (index_ > 0) {
    for (int i = 0; i < 3; ++i) {
      gyro_bias_[i] += gyro_step_ * gyro_walk_.normal(k, i);
      accel_bias_[i] += accel_step_ * accel_walk_.normal(k, i);
    }
  }
  *out = ideal_imu_sample(trajectory_.state_at(stamp), T_base_imu_, params_.gravity);
  for (int i = 0; i < 3; ++i) {
    out->gyro[i] += gyro_bias_[i] + gyro_white_ * gyro_noise_.normal(k, i);
    out->accel[i] += accel_bias_[i] + accel_white_ * accel_noise_.normal(k, i);
  }
  ++index_;
  return true;
}

}  // namespace avm::sim
