// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/fusion/core/imu_wheel_mode.h"

#include "avm/sdk/status.h"

namespace avm::fusion {
namespace {

constexpr uint32_t kRearMask = (1u << 2) | (1u << 3);
constexpr double kInitialSpeedStddev = 1.0;  // [m/s]
constexpr int kImuCheckpointStride = 8;

}  // namespace

ImuWheelMode::ImuWheelMode(const FusionOptions& options, const sdk::Rig* rig)
    : options_(options),
      wheels_(wheel_config_from_rig(rig, name_)),
      imu_(imu_config_from_rig(rig, name_)),
      model_(wheels_, options),
      imu_order_(name_, "imu"),
      wheel_order_(name_, "wheels"),
      replay_(seconds_to_ns(options.history_s), kImuCheckpointStride),
      slip_(options.slip_window_s, options.slip_gate_radps) {
  noise_.gyro_noise_density = options.gyro_noise_density;
  noise_.gyro_random_walk = options.gyro_random_walk;
  noise_.speed_random_walk = options.speed_random_walk;
  noise_.w1 = options.w1;
  noise_.w2 = options.w2;
  noise_.wheel_scale_stddev = options.wheel_scale_stddev;
}

void ImuWheelMode::start_if_needed(int64_t stamp_ns) {
  if (!replay_.started()) {
    ImuWheelEkf initial(&noise_, &model_, kInitialSpeedStddev, options_.gyro_initial_bias_stddev);
    initial.stamp_ns = stamp_ns - 1;  // the log holds the events after it
    replay_.start(initial);
  }
}

void ImuWheelMode::add_imu(const avm_imu_sample& sample) {
  imu_order_.check(sample.stamp_ns);
  check_finite(sample, name_);
  imu_order_.accept(sample.stamp_ns);
  SensorEvent e;
  e.kind = SensorEvent::kImu;
  e.stamp_ns = sample.stamp_ns + imu_.time_offset_ns;
  e.gyro = imu_.R_base_imu * Eigen::Vector3d(sample.gyro[0], sample.gyro[1], sample.gyro[2]);
  e.accel = imu_.R_base_imu * Eigen::Vector3d(sample.accel[0], sample.accel[1], sample.accel[2]);
  start_if_needed(e.stamp_ns);
  replay_.add(e);
  slip_.add_gyro(e.stamp_ns, e.gyro.z());
  has_imu_ = true;
  newest_imu_ns_ = e.stamp_ns;
  newest_ns_ = std::max(newest_ns_, e.stamp_ns);
}

void ImuWheelMode::add_wheels(const avm_wheel_sample& sample) {
  wheel_order_.check(sample.stamp_ns);
  check_finite(sample, name_);
  wheel_order_.accept(sample.stamp_ns);
  if ((sample.valid_mask & kRearMask) != kRearMask) {
    return;
  }
  SensorEvent e;
  e.kind = SensorEvent::kWheels;
  e.stamp_ns = sample.stamp_ns + wheels_.time_offset_ns;
  e.wheels = make_wheel_record(has_record_ ? &last_record_ : nullptr, e.stamp_ns, sample.ticks[2],
                               sample.ticks[3]);
  recent_.push_back(e.wheels);
  while (recent_.size() > 2 && recent_[1].stamp_ns <= e.stamp_ns - slip_.window_ns()) {
    recent_.pop_front();
  }
  // The rig's nominal scales, not the estimated ones: a spinning wheel must not be learnt as a
  // scale error, and arrival order must not change the decision (a correction moves the scales).
  const double bias = replay_.started() ? replay_.current().mean()[ImuWheelEkf::kB] : 0.0;
  slipping_ = slip_.slipping(recent_, model_.track_m, model_.metres_per_tick_left,
                             model_.metres_per_tick_right, bias);
  e.skip = slipping_;
  start_if_needed(e.stamp_ns);
  replay_.add(e);
  last_record_ = e.wheels;
  has_record_ = true;
  newest_ns_ = std::max(newest_ns_, e.stamp_ns);
}

void ImuWheelMode::require_in_history(int64_t stamp_ns, const char* what) const {
  check_in_history(name_, what, stamp_ns, has_correction_, correction_ns_, replay_.started(),
                   replay_.started() ? replay_.oldest_checkpoint_ns() : 0);
}

avm_stamped_pose ImuWheelMode::predict(int64_t stamp_ns) {
  require_in_history(stamp_ns, "predict");
  avm_stamped_pose out{};
  out.stamp_ns = stamp_ns;
  if (!replay_.started()) {
    out.pose = to_avm_pose(Pose2{});
    out.covariance = to_avm_covariance(Eigen::Matrix3d::Zero());
    return out;
  }
  const ImuWheelEkf s = replay_.at(stamp_ns);
  const Pose2 p = s.pose();
  out.pose = to_avm_pose(p);
  out.covariance = to_avm_covariance(additive_to_right(s.pose_covariance(), p.yaw));
  return out;
}

void ImuWheelMode::correct(const avm_stamped_pose& measured) {
  const SensorEvent e = correction_event(measured, "fusion mode 'imu_wheel': correct");
  require_in_history(measured.stamp_ns, "correct");
  if (!replay_.started()) {
    throw sdk::invalid_argument("fusion mode 'imu_wheel': correct at " +
                                std::to_string(measured.stamp_ns) + " ns before any sample");
  }
  replay_.add(e);
  has_correction_ = true;
  correction_ns_ = measured.stamp_ns;
}

avm_preintegration ImuWheelMode::preintegrate(int64_t from_ns, int64_t to_ns) {
  check_preintegration_span(name_, from_ns, to_ns,
                            replay_.started() ? replay_.oldest_checkpoint_ns() : 0, newest_ns_,
                            replay_.started());
  ImuWheelEkf s = replay_.at(from_ns);
  s.relativize();
  const double bias = s.mean()[ImuWheelEkf::kB];
  replay_.replay(&s, from_ns, to_ns, /*after_strict=*/true, /*sensors_only=*/true);
  s.advance_to(to_ns);
  avm_preintegration out{};
  out.from_ns = from_ns;
  out.to_ns = to_ns;
  const Pose2 d = s.pose();
  out.T_from_to = to_avm_pose(d);
  out.covariance = to_avm_covariance(additive_to_right(s.pose_covariance(), d.yaw));
  out.observed = AVM_PREINTEGRATION_TRANSLATION | AVM_PREINTEGRATION_ROTATION;
  out.gyro_bias[2] = bias;
  const auto& P = s.covariance();
  const double var_b0 = P(ImuWheelEkf::kB0, ImuWheelEkf::kB0);
  out.dR_dgyro_bias[8] = var_b0 > 0.0 ? P(ImuWheelEkf::kTheta, ImuWheelEkf::kB0) / var_b0 : 0.0;
  return out;
}

avm_fusion_state ImuWheelMode::state() const {
  avm_fusion_state out{};
  out.stamp_ns = newest_ns_;
  out.initialized = has_imu_ && has_record_ ? 1 : 0;
  if (!replay_.started()) {
    return out;
  }
  const ImuWheelEkf& s = replay_.current();
  out.speed_mps = s.mean()[ImuWheelEkf::kV];
  out.yaw_rate_radps = s.yaw_rate();
  out.gyro_bias[2] = s.mean()[ImuWheelEkf::kB];
  if (slipping_) {
    out.flags |= AVM_FUSION_SLIP;
  }
  if (has_record_ && !fresh_left(last_record_, last_record_, model_) &&
      !fresh_right(last_record_, last_record_, model_)) {
    out.flags |= AVM_FUSION_STANDSTILL;
  }
  return out;
}

}  // namespace avm::fusion
