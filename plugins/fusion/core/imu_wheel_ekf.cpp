// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/fusion/core/imu_wheel_ekf.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

namespace avm::fusion {
namespace {

// The covariance algebra runs on dynamic-size matrices: at 12-14 states the fixed-size
// products cost a clean build ~30 s of compilation in this one file, for no measurable speed.
using Dynamic = Eigen::MatrixXd;

// A · P · Aᵀ
Dynamic sandwich(const Dynamic& A, const Dynamic& P) { return A * P * A.transpose(); }

}  // namespace

ImuWheelEkf::ImuWheelEkf(const EkfNoise* noise, const RearWheelModel* wheels, double speed_stddev,
                         double bias_stddev)
    : noise_(noise), wheels_(wheels) {
  P_(kV, kV) = speed_stddev * speed_stddev;
  P_(kB, kB) = bias_stddev * bias_stddev;
  P_(kEL, kEL) = P_(kER, kER) = noise->wheel_scale_stddev * noise->wheel_scale_stddev;
}

void ImuWheelEkf::propagate(double dt, double mean_rate, double period_s) {
  if (!(dt > 0.0)) {
    return;
  }
  const double v = x_[kV];
  const double w = mean_rate - x_[kB];
  const double tm = x_[kTheta] + 0.5 * w * dt, c = std::cos(tm), s = std::sin(tm);
  Matrix F = Matrix::Identity();
  F(kX, kTheta) = -v * s * dt;
  F(kX, kV) = c * dt;
  F(kX, kB) = 0.5 * v * s * dt * dt;
  F(kY, kTheta) = v * c * dt;
  F(kY, kV) = s * dt;
  F(kY, kB) = -0.5 * v * c * dt * dt;
  F(kTheta, kB) = -dt;
  F(kD, kV) = dt;
  F(kPhi, kB) = -dt;
  // The gyro's white noise through ω (∂s/∂ω_m), then the random walks.
  Vector g = Vector::Zero();
  g[kX] = -0.5 * v * s * dt * dt;
  g[kY] = 0.5 * v * c * dt * dt;
  g[kTheta] = dt;
  g[kPhi] = dt;
  const double white =
      noise_->gyro_noise_density * noise_->gyro_noise_density / period_s / noise_->w1;
  P_ = sandwich(F, P_) + white * Dynamic(g * g.transpose());
  P_(kV, kV) += noise_->speed_random_walk * noise_->speed_random_walk * dt;
  P_(kB, kB) += noise_->gyro_random_walk * noise_->gyro_random_walk * dt / noise_->w1;
  x_[kX] += v * c * dt;
  x_[kY] += v * s * dt;
  x_[kTheta] += w * dt;
  x_[kD] += v * dt;
  x_[kPhi] += w * dt;
}

void ImuWheelEkf::apply(const SensorEvent& e) {
  if (e.kind == SensorEvent::kImu) {
    const double rate = e.gyro.z();
    if (!has_imu_) {
      has_imu_ = true;
      rate_ = rate;
      imu_stamp_ns_ = e.stamp_ns;
      stamp_ns = std::max(stamp_ns, e.stamp_ns);
      return;
    }
    if (e.stamp_ns > stamp_ns) {
      // The rate is linear between samples: its mean over [stamp, e.stamp] (trapezoidal).
      const double span = static_cast<double>(e.stamp_ns - imu_stamp_ns_);
      const double f = static_cast<double>(stamp_ns - imu_stamp_ns_) / span;
      const double start_rate = rate_ + f * (rate - rate_);
      propagate(1e-9 * static_cast<double>(e.stamp_ns - stamp_ns), 0.5 * (start_rate + rate),
                1e-9 * span);
      stamp_ns = e.stamp_ns;
    }
    imu_period_s_ = 1e-9 * static_cast<double>(e.stamp_ns - imu_stamp_ns_);
    imu_stamp_ns_ = e.stamp_ns;
    rate_ = rate;
    return;
  }
  if (e.kind == SensorEvent::kCorrection) {
    advance_to(e.stamp_ns);
    correct_pose(e.pose, e.covariance);
    return;
  }
  if (e.kind != SensorEvent::kWheels) {
    return;
  }
  advance_to(e.stamp_ns);
  if (!has_record_) {
    // The accumulators start here; the residuals get their prior.
    for (int i : {kD, kPhi, kQL, kQR}) {
      P_.row(i).setZero();
      P_.col(i).setZero();
      x_[i] = 0.0;
    }
    P_(kQL, kQL) = wheels_->quantization_variance_left() / noise_->w2;
    P_(kQR, kQR) = wheels_->quantization_variance_right() / noise_->w2;
    has_record_ = true;
    last_ = e.wheels;
    return;
  }
  if (e.skip) {
    return;
  }
  wheel_update(e.wheels);
}

void ImuWheelEkf::wheel_update(const RearWheelRecord& r) {
  const bool fl = fresh_left(last_, r, *wheels_), fr = fresh_right(last_, r, *wheels_);
  wheels_still_ = !fl && !fr;
  const double t = wheels_->track_m;
  const double dt = 1e-9 * static_cast<double>(r.stamp_ns - last_.stamp_ns);
  if (!(dt > 0.0)) {
    return;
  }
  const double dL = (r.ticks_left - last_.ticks_left) * wheels_->metres_per_tick_left;
  const double dR = (r.ticks_right - last_.ticks_right) * wheels_->metres_per_tick_right;
  // Augmented with the new residuals q_L', q_R' (indices kN, kN + 1).
  constexpr int kA = kN + 2;
  Eigen::Matrix<double, kA, 1> xa = Eigen::Matrix<double, kA, 1>::Zero();
  xa.head<kN>() = x_;
  Eigen::Matrix<double, kA, kA> Pa = Eigen::Matrix<double, kA, kA>::Zero();
  Pa.topLeftCorner<kN, kN>() = P_;
  Pa(kN, kN) = fl ? wheels_->quantization_variance_left() / noise_->w2 : 0.0;
  Pa(kN + 1, kN + 1) = fr ? wheels_->quantization_variance_right() / noise_->w2 : 0.0;
  // Per-wheel distances h(s): d_L = (1 + e_L)·(D − t·Φ/2) − f_L·(q_L' − q_L), and their
  // Jacobian H_d.
  const double arc_left = xa[kD] - 0.5 * t * xa[kPhi], arc_right = xa[kD] + 0.5 * t * xa[kPhi];
  const double scale_left = 1.0 + xa[kEL], scale_right = 1.0 + xa[kER];
  Eigen::Vector2d h(scale_left * arc_left, scale_right * arc_right);
  Eigen::Matrix<double, 2, kA> Hd = Eigen::Matrix<double, 2, kA>::Zero();
  Hd(0, kD) = scale_left;
  Hd(0, kPhi) = -0.5 * t * scale_left;
  Hd(0, kEL) = arc_left;
  Hd(1, kD) = scale_right;
  Hd(1, kPhi) = 0.5 * t * scale_right;
  Hd(1, kER) = arc_right;
  if (fl) {
    Hd(0, kQL) = 1.0;
    Hd(0, kN) = -1.0;
    h[0] += xa[kQL] - xa[kN];
  }
  if (fr) {
    Hd(1, kQR) = 1.0;
    Hd(1, kN + 1) = -1.0;
    h[1] += xa[kQR] - xa[kN + 1];
  }
  const double s2 = wheels_->slip_noise_stddev * wheels_->slip_noise_stddev;
  Eigen::Matrix2d Rd = Eigen::Matrix2d::Zero();
  Rd(0, 0) = s2 * dL * dL / noise_->w2 + 1e-12;
  Rd(1, 1) = s2 * dR * dR / noise_->w2 + 1e-12;
  // As the speed and yaw rate over the interval: z = T·d.
  Eigen::Matrix2d T;
  T << 0.5 / dt, 0.5 / dt, -1.0 / (t * dt), 1.0 / (t * dt);
  const Eigen::Vector2d z = T * Eigen::Vector2d(dL, dR);
  const Eigen::Matrix<double, 2, kA> H = T * Hd;
  const Eigen::Matrix2d R = T * Rd * T.transpose();
  const Eigen::Vector2d innovation = z - T * h;
  const Eigen::Matrix2d S = sandwich(H, Pa) + R;
  const Dynamic K = Dynamic(Pa) * Dynamic(H.transpose()) * Dynamic(S.inverse());
  xa += K * innovation;
  const Dynamic IKH = Dynamic::Identity(kA, kA) - K * Dynamic(H);
  Pa = sandwich(IKH, Pa) + sandwich(K, R);
  // Back to kN: D = Φ = 0, q ← q' where drawn afresh.
  int map[kN];
  for (int i = 0; i < kN; ++i) {
    map[i] = i;
  }
  map[kQL] = fl ? kN : kQL;
  map[kQR] = fr ? kN + 1 : kQR;
  for (int i = 0; i < kN; ++i) {
    x_[i] = xa[map[i]];
    for (int j = 0; j < kN; ++j) {
      P_(i, j) = Pa(map[i], map[j]);
    }
  }
  for (int i : {kD, kPhi}) {
    x_[i] = 0.0;
    P_.row(i).setZero();
    P_.col(i).setZero();
  }
  last_ = r;
}

void ImuWheelEkf::advance_to(int64_t t) {
  if (t <= stamp_ns) {
    return;
  }
  if (has_imu_) {
    propagate(1e-9 * static_cast<double>(t - stamp_ns), rate_, imu_period_s_);
  }
  stamp_ns = t;
}

void ImuWheelEkf::correct_pose(const Pose2& m, const Eigen::Matrix3d& Pm) {
  Eigen::Matrix<double, 3, kN> H = Eigen::Matrix<double, 3, kN>::Zero();
  H.leftCols<3>().setIdentity();
  const Eigen::Vector3d innovation(m.x - x_[kX], m.y - x_[kY], wrap_angle(m.yaw - x_[kTheta]));
  const Eigen::Matrix3d S = sandwich(H, P_) + Pm;
  const Dynamic K = Dynamic(P_) * Dynamic(H.transpose()) * Dynamic(S.inverse());
  x_ += K * innovation;
  const Dynamic IKH = Dynamic::Identity(kN, kN) - K * Dynamic(H);
  P_ = sandwich(IKH, P_) + sandwich(K, Pm);
}

void ImuWheelEkf::relativize() {
  for (int i : {kX, kY, kTheta}) {
    x_[i] = 0.0;
    P_.row(i).setZero();
    P_.col(i).setZero();
  }
  x_[kB0] = x_[kB];
  P_.row(kB0) = P_.row(kB);
  P_.col(kB0) = P_.col(kB);
  P_(kB0, kB0) = P_(kB, kB);
}

}  // namespace avm::fusion
