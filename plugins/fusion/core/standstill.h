// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// IMU standstill detection and the initialization it allows (the `imu` mode).
//
// Rule: at each sample, the window of the last standstill_window_s of samples (it must span at
// least 90 % of that) is STILL when every gyro axis's standard deviation is ≤
// standstill_gyro_stddev and every accelerometer axis's is ≤ standstill_accel_stddev (defaults
// about 3× and 4× the simulated MEMS part's per-sample white noise, 3.4e-3 rad/s and 0.024
// m/s² at 200 Hz; a car pulling away at ≥ 0.3 m/s² or turning fails it within a fraction of a
// second). A run of still windows, counted from its first window's first sample, that lasts
// init_standstill_s gives:
//   gyro bias b = mean gyro over the run, Var b = σ_g²/T_run per axis (white noise averaged
//   over T_run; Kalibr density σ_g);
//   gravity direction = mean specific force f: roll = atan2(f_y, f_z),
//   pitch = atan2(−f_x, √(f_y² + f_z²)) (base_link, REP-103).
// One estimate per run, when it reaches init_standstill_s (not refined later: the samples of a
// run's last fraction of a second may already hold the pull-away).
// Limitation: a steady straight acceleration looks like standing on a slope to an IMU alone, so
// after the car has moved a still window is not proof of standstill; the `imu` mode therefore
// uses only the first run (the initial standstill) and the STANDSTILL flag is informational.
// Frames: samples in base_link (rotated from the IMU frame by the caller).
#ifndef AVM_PLUGINS_FUSION_CORE_STANDSTILL_H_
#define AVM_PLUGINS_FUSION_CORE_STANDSTILL_H_

#include <Eigen/Core>
#include <cstdint>
#include <deque>

#include "plugins/fusion/core/fusion_estimator.h"

namespace avm::fusion {

struct StandstillEstimate {
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();      // [rad/s]
  Eigen::Vector3d bias_variance = Eigen::Vector3d::Zero();  // [rad²/s²]
  double roll = 0.0, pitch = 0.0;                           // [rad]
  double duration_s = 0.0;
};

class StandstillDetector {
 public:
  explicit StandstillDetector(const FusionOptions& options);
  // Adds a sample; returns true when a (new or refined) estimate is ready in *out.
  bool add(int64_t stamp_ns, const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel,
           StandstillEstimate* out);
  bool still() const { return still_; }
  // Roll and pitch from the mean specific force of the current window (any motion included).
  void window_attitude(double* roll, double* pitch) const;

 private:
  struct Sample {
    int64_t stamp_ns;
    Eigen::Vector3d gyro, accel;
  };
  FusionOptions options_;
  std::deque<Sample> window_;
  Eigen::Vector3d g_sum_ = Eigen::Vector3d::Zero(), g_sq_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_sum_ = Eigen::Vector3d::Zero(), a_sq_ = Eigen::Vector3d::Zero();
  bool still_ = false;
  bool run_ = false;
  int64_t run_start_ns_ = 0;
  bool estimated_ = false;  // this run gave its estimate
  Eigen::Vector3d run_g_ = Eigen::Vector3d::Zero(), run_a_ = Eigen::Vector3d::Zero();
  int64_t run_count_ = 0;
};

void attitude_from_gravity(const Eigen::Vector3d& mean_accel, double* roll, double* pitch);

}  // namespace avm::fusion

#endif  // AVM_PLUGINS_FUSION_CORE_STANDSTILL_H_
