// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/fusion/core/fusion_estimator.h"

#include <Eigen/Geometry>
#include <cmath>

#include "avm/sdk/status.h"

namespace avm::fusion {
namespace {

struct OptionField {
  const char* name;
  double FusionOptions::*field;
  uint32_t group;
  const char* unit;
  double lo, hi;
  const char* doc;
};

// One row per FusionOptions field; defaults come from FusionOptions{}.
const OptionField kFields[] = {
    {"history_s", &FusionOptions::history_s, kCommonParams, "s", 30.0, 3600.0,
     "samples kept for preintegrate() and late corrections"},
    {"slip_noise_stddev", &FusionOptions::slip_noise_stddev, kWheelParams, "", 0.0, 0.1,
     "relative distance noise per wheel and sample (simulator: slip_noise_stddev)"},
    {"wheel_stopped_s", &FusionOptions::wheel_stopped_s, kWheelParams, "s", 0.0, 10.0,
     "a wheel whose ticks did not change for this long is taken as standing still"},
    {"slip_window_s", &FusionOptions::slip_window_s, kWheelParams, "s", 0.05, 10.0,
     "window over which the wheel yaw rate is compared with the gyro's"},
    {"slip_gate_radps", &FusionOptions::slip_gate_radps, kWheelParams, "rad/s", 1e-4, 10.0,
     "SLIP is flagged when wheel and gyro yaw rates differ by more over the window"},
    {"gyro_noise_density", &FusionOptions::gyro_noise_density, kGyroParams, "rad/s/sqrt(Hz)", 0.0,
     1.0, "gyroscope white noise density (Kalibr gyroscope_noise_density)"},
    {"gyro_random_walk", &FusionOptions::gyro_random_walk, kGyroParams, "rad/s^2/sqrt(Hz)", 0.0,
     1.0, "gyroscope bias random walk (Kalibr gyroscope_random_walk)"},
    {"gyro_initial_bias_stddev", &FusionOptions::gyro_initial_bias_stddev, kGyroParams, "rad/s",
     0.0, 1.0, "prior standard deviation of the gyroscope's turn-on bias, per axis"},
    {"gravity", &FusionOptions::gravity, kStandstillParams, "m/s^2", 9.0, 10.5, "local gravity"},
    {"standstill_window_s", &FusionOptions::standstill_window_s, kStandstillParams, "s", 0.05, 10.0,
     "window of the IMU standstill test"},
    {"standstill_gyro_stddev", &FusionOptions::standstill_gyro_stddev, kStandstillParams, "rad/s",
     1e-6, 1.0, "standing still: each gyro axis's standard deviation over the window at most this"},
    {"standstill_accel_stddev", &FusionOptions::standstill_accel_stddev, kStandstillParams, "m/s^2",
     1e-6, 10.0, "standing still: each accelerometer axis's standard deviation at most this"},
    {"init_standstill_s", &FusionOptions::init_standstill_s, kStandstillParams, "s", 0.05, 60.0,
     "standing still this long initializes attitude and gyro bias"},
    {"init_timeout_s", &FusionOptions::init_timeout_s, kStandstillParams, "s", 0.1, 600.0,
     "without standstill, initialize after this long with zero gyro bias"},
    {"w1", &FusionOptions::w1, kEkfParams, "", 1e-6, 1e6,
     "fusion weight of the IMU: the gyro process noise is sigma^2/w1"},
    {"w2", &FusionOptions::w2, kEkfParams, "", 1e-6, 1e6,
     "fusion weight of the wheels: the wheel measurement noise is sigma^2/w2"},
    {"wheel_scale_stddev", &FusionOptions::wheel_scale_stddev, kEkfParams, "", 0.0, 0.2,
     "prior standard deviation of each rear wheel's scale error (estimated; simulator: "
     "wheel_radius_error); 0 fixes the scales at the rig's radii"},
    {"speed_random_walk", &FusionOptions::speed_random_walk, kSpeedParams, "m/s/sqrt(s)", 1e-4,
     100.0, "process noise of the EKF's speed (acceleration power spectral density, square root)"},
};

bool selected(uint32_t group, uint32_t groups) { return (group & groups) != 0; }

std::string prefix(const std::string& mode) { return "fusion mode '" + mode + "': "; }

}  // namespace

int64_t seconds_to_ns(double s) { return std::llround(s * 1e9); }

std::vector<sdk::ParamSpec> fusion_param_specs(uint32_t groups) {
  const FusionOptions defaults;
  std::vector<sdk::ParamSpec> specs;
  for (const OptionField& f : kFields) {
    if (selected(f.group, groups)) {
      specs.push_back(
          sdk::ParamSpec::Double(f.name, defaults.*f.field, f.unit, f.doc).range(f.lo, f.hi));
    }
  }
  return specs;
}

FusionOptions fusion_options_from(const sdk::Params& params, uint32_t groups) {
  FusionOptions o;
  for (const OptionField& f : kFields) {
    if (selected(f.group, groups)) {
      o.*f.field = params.get_double(f.name);
    }
  }
  return o;
}

WheelConfig wheel_config_from_rig(const sdk::Rig* rig, const std::string& mode) {
  if (rig == nullptr) {
    throw sdk::invalid_argument(prefix(mode) +
                                "no rig was given; the mode needs the rig's wheels (radii_m, "
                                "ticks_per_revolution, rear_track_m)");
  }
  if (!rig->wheels) {
    throw sdk::invalid_argument(prefix(mode) + "the rig '" + rig->name +
                                "' has no wheels; the mode needs wheel odometry (rig key "
                                "wheels: radii_m, ticks_per_revolution, rear_track_m)");
  }
  const sdk::RigWheels& w = *rig->wheels;
  const char* names[4] = {"front left", "front right", "rear left", "rear right"};
  std::string problems;
  for (int i = 0; i < 4; ++i) {
    if (!(w.radii_m[i] > 0.0) || !std::isfinite(w.radii_m[i])) {
      problems += "; wheels.radii_m[" + std::to_string(i) + "] (" + names[i] +
                  ") = " + std::to_string(w.radii_m[i]) + " m: must be > 0";
    }
  }
  if (w.ticks_per_revolution < 1) {
    problems += "; wheels.ticks_per_revolution = " + std::to_string(w.ticks_per_revolution) +
                ": must be >= 1";
  }
  if (!(w.rear_track_m > 0.0) || !std::isfinite(w.rear_track_m)) {
    problems += "; wheels.rear_track_m = " + std::to_string(w.rear_track_m) + " m: must be > 0";
  }
  if (!problems.empty()) {
    throw sdk::invalid_argument(prefix(mode) + "rig '" + rig->name + "'" + problems);
  }
  WheelConfig c;
  c.radii_m = w.radii_m;
  c.ticks_per_revolution = w.ticks_per_revolution;
  c.rear_track_m = w.rear_track_m;
  c.front_track_m = w.front_track_m;
  c.wheelbase_m = w.wheelbase_m;
  c.time_offset_ns = seconds_to_ns(w.time_offset_s);
  return c;
}

ImuConfig imu_config_from_rig(const sdk::Rig* rig, const std::string& mode) {
  if (rig == nullptr) {
    throw sdk::invalid_argument(prefix(mode) +
                                "no rig was given; the mode needs the rig's IMU (imu.T_base_imu)");
  }
  if (!rig->imu) {
    throw sdk::invalid_argument(prefix(mode) + "the rig '" + rig->name +
                                "' has no IMU; the mode needs one (rig key imu.T_base_imu)");
  }
  const double* q = rig->imu->T_base_imu.rotation_xyzw;
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-6) {
    throw sdk::invalid_argument(prefix(mode) + "rig '" + rig->name +
                                "': imu.T_base_imu rotation quaternion has norm " +
                                std::to_string(norm) + ", expected 1");
  }
  ImuConfig c;
  c.R_base_imu = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
  c.time_offset_ns = seconds_to_ns(rig->imu->time_offset_s);
  return c;
}

void StampOrder::check(int64_t stamp_ns) const {
  if (has_ && stamp_ns <= last_ns_) {
    throw sdk::invalid_argument(
        prefix(mode_) + sensor_ + " sample at " + std::to_string(stamp_ns) + " ns is " +
        (stamp_ns == last_ns_ ? "a duplicate of" : "older than") + " the previous " + sensor_ +
        " sample at " + std::to_string(last_ns_) + " ns (stamps must increase per sensor)");
  }
}

void check_finite(const avm_imu_sample& s, const std::string& mode) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(s.gyro[i]) || !std::isfinite(s.accel[i])) {
      throw sdk::invalid_argument(prefix(mode) + "imu sample at " + std::to_string(s.stamp_ns) +
                                  " ns holds a non-finite gyro or accel value");
    }
  }
}

void check_finite(const avm_wheel_sample& s, const std::string& mode) {
  if ((s.valid_mask & ~0xFu) != 0) {
    throw sdk::invalid_argument(prefix(mode) + "wheels sample at " + std::to_string(s.stamp_ns) +
                                " ns has valid_mask " + std::to_string(s.valid_mask) +
                                " with bits beyond the four wheels");
  }
}

void check_in_history(const std::string& mode, const char* what, int64_t stamp_ns,
                      bool has_correction, int64_t correction_ns, bool started, int64_t oldest_ns) {
  if (has_correction && stamp_ns < correction_ns) {
    throw sdk::invalid_argument(prefix(mode) + what + " at " + std::to_string(stamp_ns) +
                                " ns is before the last correction at " +
                                std::to_string(correction_ns) + " ns");
  }
  if (started && stamp_ns < oldest_ns) {
    throw sdk::invalid_argument(prefix(mode) + what + " at " + std::to_string(stamp_ns) +
                                " ns is older than the history held (" +
                                std::to_string(oldest_ns) + " ns on, history_s)");
  }
}

void check_preintegration_span(const std::string& mode, int64_t from_ns, int64_t to_ns,
                               int64_t oldest_ns, int64_t newest_ns, bool has_samples) {
  if (from_ns >= to_ns) {
    throw sdk::invalid_argument(prefix(mode) + "preintegrate from " + std::to_string(from_ns) +
                                " ns to " + std::to_string(to_ns) + " ns: from must be < to");
  }
  if (!has_samples) {
    throw sdk::invalid_argument(prefix(mode) + "preintegrate: no samples yet");
  }
  if (from_ns < oldest_ns || to_ns > newest_ns) {
    throw sdk::invalid_argument(prefix(mode) + "preintegrate from " + std::to_string(from_ns) +
                                " ns to " + std::to_string(to_ns) +
                                " ns: outside the samples held, " + std::to_string(oldest_ns) +
                                " .. " + std::to_string(newest_ns) + " ns (history_s)");
  }
}

}  // namespace avm::fusion
