// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The simulated IMU: samples at rate_hz of the true angular rate and specific force at the IMU
// (lever arm T_base_imu from the rig), plus white noise and a bias random walk, parameterised
// in Kalibr's continuous-time units (imu.yaml: gyroscope_noise_density [rad/s/√Hz],
// gyroscope_random_walk [rad/s²/√Hz], accelerometer_noise_density [m/s²/√Hz],
// accelerometer_random_walk [m/s³/√Hz]). Discrete per sample, Δt = 1/rate:
//   white σ_d = σ_c·√rate;  bias b_k = b_{k−1} + σ_b·√Δt·n_k,  b_0 ~ N(0, initial stddev²).
// Ideal measurements (frames: imu ← base via R_imu_base = T_base_imu.linear()ᵀ; r = lever arm
// T_base_imu.translation() in base_link):
//   gyro  = R_imu_base·ω_base
//   accel = R_imu_base·(a_base + α×r + ω×(ω×r) − R_base_world·g_world),  g_world = (0, 0, −g)
// Sample k is at stamp k·1e9/rate ns (rounded), k = 0 .. while ≤ trajectory.end_ns().
//
// Defaults are consumer MEMS (Bosch BMI088 class): gyro noise 0.014 °/s/√Hz (BMI088
// datasheet) = 2.4e-4 rad/s/√Hz; accel noise 175 µg/√Hz (BMI088 datasheet, ±3 g) = 1.7e-3
// m/s²/√Hz; random walks 2.0e-5 rad/s²/√Hz and 3.0e-3 m/s³/√Hz, the values Kalibr's and
// VINS' example configs use for such parts (datasheets give none); turn-on bias ±1 °/s and
// ±20 mg (BMI088) taken as 1σ 5e-3 rad/s and 0.05 m/s².
//
// Randomness: CounterRng keyed (seed, kGyroNoise/kAccelNoise, sample index, axis) for white
// noise and (seed, kGyroBiasWalk/kAccelBiasWalk, sample index, axis) for the walk; the walk is
// a running sum, so the generator is sequential (one instance per stream of samples).
// Thread-safety: one thread per instance; the Trajectory is only read.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_IMU_SIMULATOR_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_IMU_SIMULATOR_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "plugins/sources/garage_sim/sim/rng.h"
#include "plugins/sources/garage_sim/sim/trajectory.h"

namespace avm::sim {

struct ImuParams {
  double rate_hz = 200.0;                           // [Hz]
  double gyroscope_noise_density = 2.4e-4;          // [rad/s/√Hz]
  double gyroscope_random_walk = 2.0e-5;            // [rad/s²/√Hz]
  double accelerometer_noise_density = 1.7e-3;      // [m/s²/√Hz]
  double accelerometer_random_walk = 3.0e-3;        // [m/s³/√Hz]
  double gyroscope_initial_bias_stddev = 5e-3;      // [rad/s] per axis, turn-on bias
  double accelerometer_initial_bias_stddev = 0.05;  // [m/s²] per axis, turn-on bias
  double gravity = 9.81;                            // [m/s²]
};

std::vector<std::string> validate_imu_params(const ImuParams& params);

// The noise-free sample of `state` (stamp copied from it).
avm_imu_sample ideal_imu_sample(const VehicleState& state, const Eigen::Isometry3d& T_base_imu,
                                double gravity);

class ImuSimulator {
 public:
  ImuSimulator(const Trajectory& trajectory, const Eigen::Isometry3d& T_base_imu,
               const ImuParams& params, uint64_t seed);

  // The next sample; false once past the trajectory's end.
  bool next(avm_imu_sample* out);
  int64_t sample_count() const;  // total samples the drive yields
  // The bias of the last sample returned (the first sample's before any call).
  const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }
  const Eigen::Vector3d& accel_bias() const { return accel_bias_; }

 private:
  const Trajectory& trajectory_;
  Eigen::Isometry3d T_base_imu_;
  ImuParams params_;
  CounterRng gyro_noise_, accel_noise_, gyro_walk_, accel_walk_;
  double gyro_white_, accel_white_, gyro_step_, accel_step_;
  Eigen::Vector3d gyro_bias_, accel_bias_;
  int64_t index_ = 0;
};

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_IMU_SIMULATOR_H_
