// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/fusion/core/wheel_odometry.h"

#include <cmath>

namespace avm::fusion {

RearWheelModel::RearWheelModel(const WheelConfig& w, const FusionOptions& o)
    : metres_per_tick_left(2.0 * M_PI * w.radii_m[2] / static_cast<double>(w.ticks_per_revolution)),
      metres_per_tick_right(2.0 * M_PI * w.radii_m[3] /
                            static_cast<double>(w.ticks_per_revolution)),
      track_m(w.rear_track_m),
      slip_noise_stddev(o.slip_noise_stddev),
      stopped_ns(o.wheel_stopped_s * 1e9) {}

double RearWheelModel::quantization_variance_left() const {
  return metres_per_tick_left * metres_per_tick_left / 12.0;
}
double RearWheelModel::quantization_variance_right() const {
  return metres_per_tick_right * metres_per_tick_right / 12.0;
}

RearWheelRecord make_wheel_record(const RearWheelRecord* previous, int64_t stamp_ns,
                                  int64_t ticks_left, int64_t ticks_right) {
  RearWheelRecord r;
  r.stamp_ns = stamp_ns;
  r.ticks_left = static_cast<double>(ticks_left);
  r.ticks_right = static_cast<double>(ticks_right);
  // The first record counts as a change: nothing says the wheel stood still before it.
  r.last_change_left_ns = previous == nullptr || previous->ticks_left != r.ticks_left
                              ? stamp_ns
                              : previous->last_change_left_ns;
  r.last_change_right_ns = previous == nullptr || previous->ticks_right != r.ticks_right
                               ? stamp_ns
                               : previous->last_change_right_ns;
  return r;
}

bool fresh_left(const RearWheelRecord& from, const RearWheelRecord& to, const RearWheelModel& m) {
  return to.ticks_left != from.ticks_left ||
         static_cast<double>(to.stamp_ns - to.last_change_left_ns) < m.stopped_ns;
}
bool fresh_right(const RearWheelRecord& from, const RearWheelRecord& to, const RearWheelModel& m) {
  return to.ticks_right != from.ticks_right ||
         static_cast<double>(to.stamp_ns - to.last_change_right_ns) < m.stopped_ns;
}

void WheelIntegrator::reset() {
  delta_ = Pose2{};
  P_.setZero();
  P_(3, 3) = model_.quantization_variance_left();
  P_(4, 4) = model_.quantization_variance_right();
}

void WheelIntegrator::restart() {
  delta_ = Pose2{};
  P_.topRows<3>().setZero();
  P_.leftCols<3>().setZero();
}

void WheelIntegrator::step(const RearWheelRecord& from, const RearWheelRecord& to,
                           double extra_variance) {
  const bool fresh_l = fresh_left(from, to, model_), fresh_r = fresh_right(from, to, model_);
  const double dL = (to.ticks_left - from.ticks_left) * model_.metres_per_tick_left;
  const double dR = (to.ticks_right - from.ticks_right) * model_.metres_per_tick_right;
  const double ds = 0.5 * (dL + dR), dth = (dR - dL) / model_.track_m;
  const double u = delta_.yaw + 0.5 * dth, cu = std::cos(u), su = std::sin(u);
  // Jacobians of the new pose: F on the old pose, B on the increments' errors (δd_L, δd_R).
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 2) = -ds * su;
  F(1, 2) = ds * cu;
  Eigen::Matrix<double, 3, 2> G;  // on (ds, dθ)
  G << cu, -0.5 * ds * su, su, 0.5 * ds * cu, 0.0, 1.0;
  Eigen::Matrix2d D;  // (ds, dθ) on (d_L, d_R)
  D << 0.5, 0.5, -1.0 / model_.track_m, 1.0 / model_.track_m;
  const Eigen::Matrix<double, 3, 2> B = G * D;
  // Augmented error (δx, δy, δθ, q_L, q_R, q_L', q_R', n_L, n_R) → new (δx, δy, δθ, q_L, q_R).
  Eigen::Matrix<double, 9, 9> C = Eigen::Matrix<double, 9, 9>::Zero();
  C.topLeftCorner<5, 5>() = P_;
  C(5, 5) = model_.quantization_variance_left();
  C(6, 6) = model_.quantization_variance_right();
  const double s2 = model_.slip_noise_stddev * model_.slip_noise_stddev;
  C(7, 7) = s2 * dL * dL + extra_variance;  // the increment errs by −n·d (+ extrapolation)
  C(8, 8) = s2 * dR * dR + extra_variance;
  // δd_w = fresh·(q_w' − q_w) + ν_w, with ν_w the slip (and extrapolation) term.
  Eigen::Matrix<double, 2, 9> E = Eigen::Matrix<double, 2, 9>::Zero();
  if (fresh_l) {
    E(0, 3) = -1.0;
    E(0, 5) = 1.0;
  }
  if (fresh_r) {
    E(1, 4) = -1.0;
    E(1, 6) = 1.0;
  }
  E(0, 7) = 1.0;
  E(1, 8) = 1.0;
  Eigen::Matrix<double, 5, 9> J = Eigen::Matrix<double, 5, 9>::Zero();
  J.topLeftCorner<3, 3>() = F;
  J.topRows<3>() += B * E;
  J(3, fresh_l ? 5 : 3) = 1.0;
  J(4, fresh_r ? 6 : 4) = 1.0;
  P_ = J * C * J.transpose();
  delta_.x += ds * cu;
  delta_.y += ds * su;
  delta_.yaw += dth;
}

void SlipMonitor::add_gyro(int64_t stamp_ns, double rate_z) {
  gyro_.push_back({stamp_ns, rate_z});
  while (gyro_.size() > 2 && gyro_.front().stamp_ns < stamp_ns - window_ns_ - 1'000'000'000) {
    gyro_.pop_front();
  }
}

bool SlipMonitor::gyro_yaw_change(int64_t t0, int64_t t1, double bias, double* out) const {
  if (gyro_.size() < 2 || gyro_.front().stamp_ns > t0 || gyro_.back().stamp_ns < t1) {
    return false;
  }
  double sum = 0.0;
  for (size_t i = 1; i < gyro_.size(); ++i) {
    const int64_t a = std::max(gyro_[i - 1].stamp_ns, t0), b = std::min(gyro_[i].stamp_ns, t1);
    if (b <= a) {
      continue;
    }
    const double span = static_cast<double>(gyro_[i].stamp_ns - gyro_[i - 1].stamp_ns);
    const auto rate_at = [&](int64_t t) {
      const double f = static_cast<double>(t - gyro_[i - 1].stamp_ns) / span;
      return gyro_[i - 1].rate + f * (gyro_[i].rate - gyro_[i - 1].rate);
    };
    sum += 0.5 * (rate_at(a) + rate_at(b)) * 1e-9 * static_cast<double>(b - a);
  }
  *out = sum - bias * 1e-9 * static_cast<double>(t1 - t0);
  return true;
}

bool SlipMonitor::slipping(const std::deque<RearWheelRecord>& records, double track_m,
                           double m_left, double m_right, double bias) const {
  if (records.size() < 2) {
    return false;
  }
  const RearWheelRecord& last = records.back();
  size_t i = records.size() - 1;
  while (i > 0 && records[i - 1].stamp_ns >= last.stamp_ns - window_ns_) {
    --i;
  }
  if (i == records.size() - 1) {
    --i;  // at least one interval
  }
  const RearWheelRecord& first = records[i];
  double gyro = 0.0;
  if (!gyro_yaw_change(first.stamp_ns, last.stamp_ns, bias, &gyro)) {
    return false;
  }
  const double wheel = ((last.ticks_right - first.ticks_right) * m_right -
                        (last.ticks_left - first.ticks_left) * m_left) /
                       track_m;
  const double span_s = 1e-9 * static_cast<double>(last.stamp_ns - first.stamp_ns);
  return std::abs(wheel - gyro) / span_s > gate_;
}

}  // namespace avm::fusion
