// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The common shape of the three fusion modes (wheel_mode.h, imu_mode.h, imu_wheel_mode.h): the
// FusionModePlugin contract (sdk/include/avm/sdk/estimation_families.h, ABI 0.4) without the
// plugin machinery, so that tests drive the algorithms directly; the plugins (fusion_plugin.h)
// only forward to them. Also the options every mode reads, the rig checks and the input checks.
//
// Contract (all modes):
//   - add_imu / add_wheels: stamps must increase per sensor; an out-of-order or duplicate sample
//     throws sdk::Error(INVALID_ARGUMENT) naming the mode, the sensor and both stamps, and
//     leaves the estimator unchanged. Non-finite values are refused the same way. The rig's
//     time offsets (imu.time_offset_s, wheels.time_offset_s) are added to the stamps on arrival;
//     every stamp below (predict, correct, preintegrate, state) is in base time.
//   - predict(t): T_odom_base at any t ≥ the last correction and not older than the history, with
//     its 6×6 covariance (right perturbation; planar block meaningful, z/rx/ry fixed, see
//     planar_pose.h). `odom` is base_link at the mode's first sample.
//   - correct(m): a measured T_odom_base at m.stamp_ns (≥ the previous correction, inside the
//     history) with its covariance; each mode documents how it uses it.
//   - preintegrate(from, to): the motion between two stamps from the sensors alone (no
//     correction), from < to, both inside [oldest retained sample, newest sample]; outside the
//     history it throws INVALID_ARGUMENT naming the stamps and the span held.
//   - Samples are kept for history_s (bounded memory; the newest minus history_s is the oldest).
// Thread-safety: none (the host never calls one instance from two threads).
#ifndef AVM_PLUGINS_FUSION_CORE_FUSION_ESTIMATOR_H_
#define AVM_PLUGINS_FUSION_CORE_FUSION_ESTIMATOR_H_

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "avm/sdk/params.h"
#include "avm/sdk/rig.h"

namespace avm::fusion {

// Defaults match the garage simulator's sensor models (imu_simulator.h, wheel_simulator.h).
struct FusionOptions {
  double history_s = 60.0;  // [s] samples kept for preintegrate() and late corrections
  // Wheels.
  double slip_noise_stddev = 0.002;  // relative distance noise per wheel and sample
  double wheel_stopped_s = 0.5;      // [s] ticks unchanged this long: the wheel stands still
  double slip_window_s = 0.5;        // [s] window of the wheel/gyro yaw-rate comparison
  double slip_gate_radps = 0.05;     // [rad/s] SLIP when the two differ by more over the window
  // Gyroscope (Kalibr continuous-time densities).
  double gyro_noise_density = 2.4e-4;      // [rad/s/√Hz]
  double gyro_random_walk = 2.0e-5;        // [rad/s²/√Hz]
  double gyro_initial_bias_stddev = 5e-3;  // [rad/s] prior of the turn-on bias
  double gravity = 9.81;                   // [m/s²]
  // Standstill detection and initialization (imu mode).
  double standstill_window_s = 1.0;      // [s] window of the standstill test
  double standstill_gyro_stddev = 0.01;  // [rad/s] per axis, at most, over the window
  double standstill_accel_stddev = 0.1;  // [m/s²] per axis, at most, over the window
  double init_standstill_s = 2.0;        // [s] standing still needed to initialize
  double init_timeout_s = 10.0;          // [s] then initialize anyway, with zero bias
  // EKF (imu_wheel).
  double w1 = 1.0;                 // fusion weight of the IMU: process noise σ²/w1
  double w2 = 1.0;                 // fusion weight of the wheels: measurement noise σ²/w2
  double speed_random_walk = 1.5;  // [m/s/√s] speed process noise (acceleration PSD)
  // Prior σ of each rear wheel's relative scale error. Tighter than the simulator's 0.5 %
  // radius spread on purpose: the gyro still measures the difference of the two, and a tight
  // prior keeps pose corrections from moving their mean (the distance scale) frame to frame.
  double wheel_scale_stddev = 0.002;
};

// Parameter groups: each mode declares only the parameters it reads.
enum : uint32_t {
  kCommonParams = 1u << 0,      // history_s
  kWheelParams = 1u << 1,       // slip_noise_stddev, wheel_stopped_s, slip_*
  kGyroParams = 1u << 2,        // gyro_noise_density, gyro_random_walk, gyro_initial_bias_stddev
  kStandstillParams = 1u << 3,  // gravity, standstill_*, init_*
  kEkfParams = 1u << 4,         // w1, w2, wheel_scale_stddev
  kSpeedParams = 1u << 5,       // speed_random_walk
};
// The parameters of FusionOptions as ParamSpecs (names = field names, defaults =
// FusionOptions{}, ranges checked by the SDK) and back, for the groups given.
std::vector<sdk::ParamSpec> fusion_param_specs(uint32_t groups);
FusionOptions fusion_options_from(const sdk::Params& params, uint32_t groups);

// The rear wheel geometry a mode uses, from the rig.
struct WheelConfig {
  std::array<double, 4> radii_m{};  // FL FR RL RR
  int64_t ticks_per_revolution = 0;
  double rear_track_m = 0.0;
  double front_track_m = 0.0;
  double wheelbase_m = 0.0;
  int64_t time_offset_ns = 0;
};
struct ImuConfig {
  Eigen::Matrix3d R_base_imu = Eigen::Matrix3d::Identity();
  int64_t time_offset_ns = 0;
};

// Throw sdk::Error(INVALID_ARGUMENT) "fusion mode '<mode>': ..." when the rig is null or lacks
// what the mode needs (wheels: radii > 0, ticks_per_revolution ≥ 1, rear_track_m > 0; IMU: a
// proper rotation in T_base_imu).
WheelConfig wheel_config_from_rig(const sdk::Rig* rig, const std::string& mode);
ImuConfig imu_config_from_rig(const sdk::Rig* rig, const std::string& mode);

// Refuses a sample whose stamp does not increase, naming the sensor and both stamps.
class StampOrder {
 public:
  StampOrder(std::string mode, std::string sensor)
      : mode_(std::move(mode)), sensor_(std::move(sensor)) {}
  void check(int64_t stamp_ns) const;  // throws; does not record
  void accept(int64_t stamp_ns) {
    last_ns_ = stamp_ns;
    has_ = true;
  }

 private:
  std::string mode_, sensor_;
  int64_t last_ns_ = 0;
  bool has_ = false;
};

// Throw naming the mode, sensor and stamp when a value is not finite.
void check_finite(const avm_imu_sample& sample, const std::string& mode);
void check_finite(const avm_wheel_sample& sample, const std::string& mode);

class FusionEstimator {
 public:
  virtual ~FusionEstimator() = default;
  virtual uint32_t required_sensors() const = 0;
  virtual void add_imu(const avm_imu_sample& sample) = 0;
  virtual void add_wheels(const avm_wheel_sample& sample) = 0;
  virtual avm_stamped_pose predict(int64_t stamp_ns) = 0;
  virtual void correct(const avm_stamped_pose& measured) = 0;
  virtual avm_preintegration preintegrate(int64_t from_ns, int64_t to_ns) = 0;
  virtual avm_fusion_state state() const = 0;
};

// Throws naming the mode when [from, to] is not inside [oldest, newest] or from ≥ to.
void check_preintegration_span(const std::string& mode, int64_t from_ns, int64_t to_ns,
                               int64_t oldest_ns, int64_t newest_ns, bool has_samples);

// Throws naming the mode when `what` (predict, correct) at stamp_ns is before the last
// correction (when there was one) or older than the oldest stamp the history holds (once
// started).
void check_in_history(const std::string& mode, const char* what, int64_t stamp_ns,
                      bool has_correction, int64_t correction_ns, bool started, int64_t oldest_ns);

int64_t seconds_to_ns(double s);

}  // namespace avm::fusion

#endif  // AVM_PLUGINS_FUSION_CORE_FUSION_ESTIMATOR_H_
