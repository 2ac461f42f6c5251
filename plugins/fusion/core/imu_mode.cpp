// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/fusion/core/imu_mode.h"

#include <Eigen/Geometry>
#include <cmath>

#include "avm/sdk/status.h"

namespace avm::fusion {
namespace {

constexpr double kRestSpeedStddev = 0.01;  // [m/s] speed when initialized at a standstill
constexpr int kImuCheckpointStride = 8;

Eigen::Matrix3d rot_z(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

double ImuMode::State::yaw() const { return std::atan2(R(1, 0), R(0, 0)); }

double ImuMode::State::forward_speed() const {
  if (has_speed) {
    return speed;
  }
  const double psi = yaw();
  return v.x() * std::cos(psi) + v.y() * std::sin(psi);
}

void ImuMode::State::step(const Eigen::Vector3d& mean_rate, const Eigen::Vector3d& mean_accel,
                          double dt) {
  if (!(dt > 0.0)) {
    return;
  }
  const Eigen::Vector3d w = mean_rate - bias;
  const Eigen::Matrix3d R_mid = R * so3_exp(0.5 * w * dt);
  const double psi = std::atan2(R_mid(1, 0), R_mid(0, 0)), c = std::cos(psi), s = std::sin(psi);
  const double speed_now = forward_speed();
  R = R * so3_exp(w * dt);
  if (has_speed) {
    p.x() += speed * c * dt;
    p.y() += speed * s * dt;
    const double psi1 = yaw();
    v = Eigen::Vector3d(speed * std::cos(psi1), speed * std::sin(psi1), 0.0);
  } else {
    const Eigen::Vector3d a = R_mid * mean_accel - Eigen::Vector3d(0.0, 0.0, options->gravity);
    p += v * dt + 0.5 * a * dt * dt;
    v += a * dt;
  }
  Matrix5d F = Matrix5d::Identity();
  F(0, 2) = -speed_now * s * dt;
  F(1, 2) = speed_now * c * dt;
  F(0, 3) = c * dt;
  F(1, 3) = s * dt;
  F(2, 4) = -dt;
  P = F * P * F.transpose();
  const double g2 = options->gyro_noise_density * options->gyro_noise_density;
  const double bw2 = options->gyro_random_walk * options->gyro_random_walk;
  P(2, 2) += g2 / period_s * dt * dt;
  P(3, 3) += options->speed_random_walk * options->speed_random_walk * dt;
  P(4, 4) += bw2 * dt;
  bias_variance += Eigen::Vector3d::Constant(bw2 * dt);
  if (pre) {
    pre->step(w, dt, period_s);
  }
}

void ImuMode::State::apply(const SensorEvent& e) {
  if (e.kind == SensorEvent::kImu) {
    if (!has_imu) {
      has_imu = true;
    } else if (initialized && e.stamp_ns > stamp_ns) {
      const double span = static_cast<double>(e.stamp_ns - imu_stamp_ns);
      const double f = static_cast<double>(stamp_ns - imu_stamp_ns) / span;
      period_s = 1e-9 * span;
      const Eigen::Vector3d r0 = rate + f * (e.gyro - rate), a0 = accel + f * (e.accel - accel);
      step(0.5 * (r0 + e.gyro), 0.5 * (a0 + e.accel),
           1e-9 * static_cast<double>(e.stamp_ns - stamp_ns));
    } else {
      period_s = 1e-9 * static_cast<double>(e.stamp_ns - imu_stamp_ns);
    }
    rate = e.gyro;
    accel = e.accel;
    imu_stamp_ns = e.stamp_ns;
    stamp_ns = std::max(stamp_ns, e.stamp_ns);
    return;
  }
  if (e.kind == SensorEvent::kCorrection) {
    advance_to(e.stamp_ns);
    correct(e);
    return;
  }
  if (e.kind != SensorEvent::kBias) {
    return;
  }
  bias = e.gyro;
  bias_variance = e.accel;
  P.row(4).setZero();
  P.col(4).setZero();
  P(4, 4) = bias_variance.z();
  if (pre) {
    pre->reset_bias(bias_variance.asDiagonal());
  }
  if (!initialized) {
    initialized = true;
    R = rot_z(yaw()) * Eigen::AngleAxisd(e.pitch, Eigen::Vector3d::UnitY()).toRotationMatrix() *
        Eigen::AngleAxisd(e.roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
    v.setZero();
    P(3, 3) = kRestSpeedStddev * kRestSpeedStddev;
  }
  stamp_ns = std::max(stamp_ns, e.stamp_ns);
}

void ImuMode::State::correct(const SensorEvent& e) {
  const Pose2& m = e.pose;
  const Eigen::Matrix3d& Pm = e.covariance;
  if (has_correction && e.stamp_ns > correction_ns) {
    const double dt = 1e-9 * static_cast<double>(e.stamp_ns - correction_ns);
    const double mid = correction.yaw + 0.5 * wrap_angle(m.yaw - correction.yaw);
    const Eigen::Vector2d h(std::cos(mid), std::sin(mid));
    const Eigen::Vector2d dp(m.x - correction.x, m.y - correction.y);
    speed = h.dot(dp) / dt;
    has_speed = true;
    const Eigen::Matrix2d Pxy = correction_P.topLeftCorner<2, 2>() + Pm.topLeftCorner<2, 2>();
    const double rw2 = options->speed_random_walk * options->speed_random_walk;
    P.row(3).setZero();
    P.col(3).setZero();
    P(3, 3) = h.dot(Pxy * h) / (dt * dt) + rw2 * dt / 3.0;
  }
  R = rot_z(m.yaw - yaw()) * R;
  p.x() = m.x;
  p.y() = m.y;
  if (has_speed) {
    v = Eigen::Vector3d(speed * std::cos(m.yaw), speed * std::sin(m.yaw), 0.0);
  }
  P.topRows<3>().setZero();
  P.leftCols<3>().setZero();
  P.topLeftCorner<3, 3>() = Pm;
  has_correction = true;
  correction_ns = e.stamp_ns;
  correction = m;
  correction_P = Pm;
}

void ImuMode::State::advance_to(int64_t t) {
  if (t <= stamp_ns) {
    return;
  }
  if (initialized && has_imu) {
    step(rate, accel, 1e-9 * static_cast<double>(t - stamp_ns));
  }
  stamp_ns = t;
}

ImuMode::ImuMode(const FusionOptions& options, const sdk::Rig* rig,
                 std::function<void(const std::string&)> warn)
    : options_(options),
      imu_(imu_config_from_rig(rig, name_)),
      warn_(std::move(warn)),
      imu_order_(name_, "imu"),
      wheel_order_(name_, "wheels"),
      replay_(seconds_to_ns(options.history_s), kImuCheckpointStride),
      detector_(options) {}

void ImuMode::add_imu(const avm_imu_sample& sample) {
  imu_order_.check(sample.stamp_ns);
  check_finite(sample, name_);
  imu_order_.accept(sample.stamp_ns);
  SensorEvent e;
  e.kind = SensorEvent::kImu;
  e.stamp_ns = sample.stamp_ns + imu_.time_offset_ns;
  e.gyro = imu_.R_base_imu * Eigen::Vector3d(sample.gyro[0], sample.gyro[1], sample.gyro[2]);
  e.accel = imu_.R_base_imu * Eigen::Vector3d(sample.accel[0], sample.accel[1], sample.accel[2]);
  if (!replay_.started()) {
    State initial;
    initial.options = &options_;
    initial.stamp_ns = e.stamp_ns - 1;  // the log holds the events after it
    initial.imu_stamp_ns = e.stamp_ns;
    replay_.start(initial);
    first_ns_ = e.stamp_ns;
  }
  replay_.add(e);
  has_imu_ = true;
  newest_ns_ = e.stamp_ns;
  StandstillEstimate estimate;
  SensorEvent bias;
  bias.kind = SensorEvent::kBias;
  bias.stamp_ns = e.stamp_ns;
  const bool ready = detector_.add(e.stamp_ns, e.gyro, e.accel, &estimate);
  if (ready && !initialized_) {
    bias.gyro = estimate.gyro_bias;
    bias.accel = estimate.bias_variance;
    bias.roll = estimate.roll;
    bias.pitch = estimate.pitch;
    replay_.add(bias);
    initialized_ = true;
    init_ns_ = e.stamp_ns;
  } else if (!initialized_ && e.stamp_ns - first_ns_ >= seconds_to_ns(options_.init_timeout_s)) {
    bias.accel = Eigen::Vector3d::Constant(options_.gyro_initial_bias_stddev *
                                           options_.gyro_initial_bias_stddev);
    detector_.window_attitude(&bias.roll, &bias.pitch);
    replay_.add(bias);
    initialized_ = true;
    init_ns_ = e.stamp_ns;
    if (warn_) {
      warn_("fusion mode 'imu': no standstill of " + std::to_string(options_.init_standstill_s) +
            " s within init_timeout_s = " + std::to_string(options_.init_timeout_s) +
            " s; initialized at " + std::to_string(e.stamp_ns) +
            " ns with zero gyro bias and roll/pitch from the mean specific force");
    }
  }
}

void ImuMode::add_wheels(const avm_wheel_sample& sample) {
  // Not used by this mode; still checked, so that a broken stream is reported.
  wheel_order_.check(sample.stamp_ns);
  check_finite(sample, name_);
  wheel_order_.accept(sample.stamp_ns);
}

void ImuMode::require_in_history(int64_t stamp_ns, const char* what) const {
  check_in_history(name_, what, stamp_ns, has_correction_, correction_ns_, replay_.started(),
                   replay_.started() ? replay_.oldest_checkpoint_ns() : 0);
}

avm_stamped_pose ImuMode::predict(int64_t stamp_ns) {
  require_in_history(stamp_ns, "predict");
  avm_stamped_pose out{};
  out.stamp_ns = stamp_ns;
  if (!replay_.started()) {
    out.pose = to_avm_pose(Pose2{});
    out.covariance = to_avm_covariance(Eigen::Matrix3d::Zero());
    return out;
  }
  const State s = replay_.at(stamp_ns);
  const Pose2 p{s.p.x(), s.p.y(), s.yaw()};
  const double roll = std::atan2(s.R(2, 1), s.R(2, 2));
  const double pitch = std::asin(std::clamp(-s.R(2, 0), -1.0, 1.0));
  out.pose = to_avm_pose(p, roll, pitch);
  out.covariance = to_avm_covariance(additive_to_right(s.P.topLeftCorner<3, 3>(), p.yaw));
  return out;
}

void ImuMode::correct(const avm_stamped_pose& measured) {
  const SensorEvent e = correction_event(measured, "fusion mode 'imu': correct");
  require_in_history(measured.stamp_ns, "correct");
  if (!replay_.started()) {
    throw sdk::invalid_argument("fusion mode 'imu': correct at " +
                                std::to_string(measured.stamp_ns) + " ns before any IMU sample");
  }
  replay_.add(e);
  has_correction_ = true;
  correction_ns_ = measured.stamp_ns;
}

avm_preintegration ImuMode::preintegrate(int64_t from_ns, int64_t to_ns) {
  check_preintegration_span(name_, from_ns, to_ns,
                            replay_.started() ? replay_.oldest_checkpoint_ns() : 0, newest_ns_,
                            replay_.started());
  if (!initialized_ || from_ns < init_ns_) {
    throw sdk::Error(AVM_ERROR_RUNTIME,
                     "fusion mode 'imu': preintegrate from " + std::to_string(from_ns) +
                         " ns: the mode " +
                         (initialized_ ? "initialized only at " + std::to_string(init_ns_) + " ns"
                                       : std::string("is not initialized yet (waiting for "
                                                     "standstill)")));
  }
  State s = replay_.at(from_ns);
  s.pre = GyroIntegrator(options_.gyro_noise_density, options_.gyro_random_walk);
  s.pre->reset(s.bias_variance.asDiagonal());
  const Eigen::Vector3d bias = s.bias;
  const Eigen::Matrix3d R_from = s.R;
  const Eigen::Vector3d p_from = s.p;
  replay_.replay(&s, from_ns, to_ns, /*after_strict=*/true, /*sensors_only=*/true);
  s.advance_to(to_ns);
  avm_preintegration out{};
  out.from_ns = from_ns;
  out.to_ns = to_ns;
  const Eigen::Vector3d t = R_from.transpose() * (s.p - p_from);
  const Eigen::Quaterniond q(s.pre->delta_R());
  for (int i = 0; i < 3; ++i) {
    out.T_from_to.translation[i] = t[i];
    out.gyro_bias[i] = bias[i];
  }
  out.T_from_to.rotation_xyzw[0] = q.x();
  out.T_from_to.rotation_xyzw[1] = q.y();
  out.T_from_to.rotation_xyzw[2] = q.z();
  out.T_from_to.rotation_xyzw[3] = q.w();
  const Eigen::Matrix3d P_rot = s.pre->covariance().topLeftCorner<3, 3>();
  for (int i = 0; i < 3; ++i) {
    out.covariance.m[i * 6 + i] = kUnobservedVariance;
    for (int j = 0; j < 3; ++j) {
      out.covariance.m[(3 + i) * 6 + 3 + j] = 0.5 * (P_rot(i, j) + P_rot(j, i));
      out.dR_dgyro_bias[i * 3 + j] = s.pre->dR_dbias()(i, j);
    }
  }
  out.observed = AVM_PREINTEGRATION_ROTATION;
  return out;
}

avm_fusion_state ImuMode::state() const {
  avm_fusion_state out{};
  out.stamp_ns = newest_ns_;
  out.initialized = initialized_ ? 1 : 0;
  if (detector_.still()) {
    out.flags |= AVM_FUSION_STANDSTILL;
  }
  if (!replay_.started()) {
    return out;
  }
  const State& s = replay_.current();
  out.speed_mps = s.forward_speed();
  out.yaw_rate_radps = (s.R * (s.rate - s.bias)).z();
  for (int i = 0; i < 3; ++i) {
    out.gyro_bias[i] = s.bias[i];
  }
  return out;
}

}  // namespace avm::fusion
