// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/fusion/core/wheel_mode.h"

#include <cmath>

#include "avm/sdk/status.h"

namespace avm::fusion {
namespace {

constexpr int64_t kRateWindowNs = 200'000'000;  // extrapolation: tick rates over 0.2 s
constexpr uint32_t kRearMask = (1u << 2) | (1u << 3);

}  // namespace

void WheelMode::State::apply(const SensorEvent& e) {
  if (e.kind == SensorEvent::kCorrection) {
    advance_to(e.stamp_ns);
    anchor = e.pose;
    P_anchor = e.covariance;
    delta.restart();
    return;
  }
  if (e.kind != SensorEvent::kWheels || e.skip) {
    return;
  }
  const RearWheelRecord& r = e.wheels;
  if (has_record) {
    delta.step(last, r);
  }
  has_record = true;
  last = r;
  stamp_ns = r.stamp_ns;
  window.push_back(r);
  while (window.size() > 2 && window[1].stamp_ns <= r.stamp_ns - kRateWindowNs) {
    window.pop_front();
  }
}

bool WheelMode::State::tick_rates(double* left, double* right, double* span_s) const {
  if (window.size() < 2) {
    return false;
  }
  *span_s = 1e-9 * static_cast<double>(window.back().stamp_ns - window.front().stamp_ns);
  *left = (window.back().ticks_left - window.front().ticks_left) / *span_s;
  *right = (window.back().ticks_right - window.front().ticks_right) / *span_s;
  return true;
}

void WheelMode::State::advance_to(int64_t t) {
  if (t <= stamp_ns) {
    return;
  }
  double rate_l = 0.0, rate_r = 0.0, span = 0.0;
  if (has_record && tick_rates(&rate_l, &rate_r, &span)) {
    const double tau = 1e-9 * static_cast<double>(t - last.stamp_ns);
    RearWheelRecord v = last;
    v.stamp_ns = t;
    v.ticks_left += rate_l * tau;
    v.ticks_right += rate_r * tau;
    // The window's rate errs by (q_end − q_start)/span: variance 2·m²/12/span² per wheel.
    const double m = std::max(model->metres_per_tick_left, model->metres_per_tick_right);
    delta.step(last, v, 2.0 * m * m / 12.0 / (span * span) * tau * tau);
    last = v;
  }
  stamp_ns = t;
}

Pose2 WheelMode::State::pose() const { return compose(anchor, delta.delta()); }

Eigen::Matrix3d WheelMode::State::covariance() const {
  return compose_covariance(anchor, P_anchor, delta.delta(), delta.pose_covariance());
}

WheelMode::WheelMode(const FusionOptions& options, const sdk::Rig* rig)
    : options_(options),
      wheels_(wheel_config_from_rig(rig, name_)),
      model_(wheels_, options),
      imu_order_(name_, "imu"),
      wheel_order_(name_, "wheels"),
      replay_(seconds_to_ns(options.history_s), 1),
      slip_(options.slip_window_s, options.slip_gate_radps) {
  if (rig->imu) {
    rig_imu_ = imu_config_from_rig(rig, name_);
  }
}

void WheelMode::add_imu(const avm_imu_sample& sample) {
  imu_order_.check(sample.stamp_ns);
  check_finite(sample, name_);
  imu_order_.accept(sample.stamp_ns);
  // Only the slip check uses the gyro: its z rate in base_link. T_base_imu from the rig when it
  // has an IMU; otherwise the IMU is taken as aligned with base_link.
  Eigen::Vector3d w(sample.gyro[0], sample.gyro[1], sample.gyro[2]);
  int64_t stamp = sample.stamp_ns;
  if (rig_imu_) {
    w = rig_imu_->R_base_imu * w;
    stamp += rig_imu_->time_offset_ns;
  }
  slip_.add_gyro(stamp, w.z());
  const bool still = has_record_ && !fresh_left(last_record_, last_record_, model_) &&
                     !fresh_right(last_record_, last_record_, model_);
  if (still) {
    if (still_since_ns_ < 0) {
      still_since_ns_ = stamp;
      still_sum_ = 0.0;
      still_count_ = 0;
    }
    still_sum_ += w.z();
    ++still_count_;
    if (stamp - still_since_ns_ >= 1'000'000'000) {
      bias_z_ = still_sum_ / static_cast<double>(still_count_);
    }
  } else {
    still_since_ns_ = -1;
  }
}

void WheelMode::add_wheels(const avm_wheel_sample& sample) {
  wheel_order_.check(sample.stamp_ns);
  check_finite(sample, name_);
  wheel_order_.accept(sample.stamp_ns);
  if ((sample.valid_mask & kRearMask) != kRearMask) {
    return;
  }
  const int64_t stamp = sample.stamp_ns + wheels_.time_offset_ns;
  SensorEvent e;
  e.kind = SensorEvent::kWheels;
  e.stamp_ns = stamp;
  e.wheels = make_wheel_record(has_record_ ? &last_record_ : nullptr, stamp, sample.ticks[2],
                               sample.ticks[3]);
  if (!replay_.started()) {
    State initial;
    initial.stamp_ns = stamp - 1;  // the log holds the events after it
    initial.model = &model_;
    initial.delta = WheelIntegrator(model_);
    replay_.start(initial);
  }
  replay_.add(e);
  last_record_ = e.wheels;
  has_record_ = true;
  newest_ns_ = std::max(newest_ns_, stamp);
  recent_.push_back(e.wheels);
  while (recent_.size() > 2 && recent_[1].stamp_ns <= stamp - slip_.window_ns()) {
    recent_.pop_front();
  }
  slipping_ = slip_.slipping(recent_, model_.track_m, model_.metres_per_tick_left,
                             model_.metres_per_tick_right, bias_z_);
}

void WheelMode::require_after_correction(int64_t stamp_ns, const char* what) const {
  check_in_history(name_, what, stamp_ns, has_correction_, correction_ns_, replay_.started(),
                   replay_.started() ? replay_.oldest_checkpoint_ns() : 0);
}

avm_stamped_pose WheelMode::predict(int64_t stamp_ns) {
  require_after_correction(stamp_ns, "predict");
  avm_stamped_pose out{};
  out.stamp_ns = stamp_ns;
  if (!replay_.started()) {  // no wheel data yet: standing at the origin of odom
    out.pose = to_avm_pose(Pose2{});
    out.covariance = to_avm_covariance(Eigen::Matrix3d::Zero());
    return out;
  }
  const State s = replay_.at(stamp_ns);
  const Pose2 p = s.pose();
  out.pose = to_avm_pose(p);
  out.covariance = to_avm_covariance(additive_to_right(s.covariance(), p.yaw));
  return out;
}

void WheelMode::correct(const avm_stamped_pose& measured) {
  const SensorEvent e = correction_event(measured, "fusion mode 'wheel': correct");
  require_after_correction(measured.stamp_ns, "correct");
  if (!replay_.started()) {
    throw sdk::invalid_argument("fusion mode 'wheel': correct at " +
                                std::to_string(measured.stamp_ns) + " ns before any wheel sample");
  }
  replay_.add(e);
  has_correction_ = true;
  correction_ns_ = measured.stamp_ns;
}

avm_preintegration WheelMode::preintegrate(int64_t from_ns, int64_t to_ns) {
  check_preintegration_span(name_, from_ns, to_ns,
                            replay_.started() ? replay_.oldest_checkpoint_ns() : 0, newest_ns_,
                            replay_.started());
  State s = replay_.at(from_ns);
  s.anchor = Pose2{};
  s.P_anchor.setZero();
  s.delta.restart();
  replay_.replay(&s, from_ns, to_ns, /*after_strict=*/true, /*sensors_only=*/true);
  s.advance_to(to_ns);
  avm_preintegration out{};
  out.from_ns = from_ns;
  out.to_ns = to_ns;
  const Pose2 d = s.delta.delta();
  out.T_from_to = to_avm_pose(d);
  out.covariance = to_avm_covariance(additive_to_right(s.delta.pose_covariance(), d.yaw));
  out.observed = AVM_PREINTEGRATION_TRANSLATION | AVM_PREINTEGRATION_ROTATION;
  return out;
}

avm_fusion_state WheelMode::state() const {
  avm_fusion_state out{};
  out.stamp_ns = newest_ns_;
  out.initialized = has_record_ ? 1 : 0;
  if (!replay_.started()) {
    return out;
  }
  const State& s = replay_.current();
  double rate_l = 0.0, rate_r = 0.0, span = 0.0;
  if (s.tick_rates(&rate_l, &rate_r, &span)) {
    const double vl = rate_l * model_.metres_per_tick_left;
    const double vr = rate_r * model_.metres_per_tick_right;
    out.speed_mps = 0.5 * (vl + vr);
    out.yaw_rate_radps = (vr - vl) / model_.track_m;
  }
  if (slipping_) {
    out.flags |= AVM_FUSION_SLIP;
  }
  if (has_record_ && !fresh_left(last_record_, last_record_, model_) &&
      !fresh_right(last_record_, last_record_, model_)) {
    out.flags |= AVM_FUSION_STANDSTILL;
  }
  out.gyro_bias[2] = bias_z_;
  return out;
}

}  // namespace avm::fusion
