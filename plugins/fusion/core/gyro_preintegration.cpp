// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/fusion/core/gyro_preintegration.h"

#include <Eigen/Geometry>
#include <cmath>

namespace avm::fusion {
namespace {

Eigen::Matrix3d hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

}  // namespace

Eigen::Matrix3d so3_exp(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (angle < 1e-12) {
    return Eigen::Matrix3d::Identity() + hat(phi);
  }
  return Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix();
}

Eigen::Vector3d so3_log(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d so3_right_jacobian(const Eigen::Vector3d& phi) {
  const double a = phi.norm();
  const Eigen::Matrix3d W = hat(phi);
  if (a < 1e-6) {
    return Eigen::Matrix3d::Identity() - 0.5 * W + W * W / 6.0;
  }
  return Eigen::Matrix3d::Identity() - (1.0 - std::cos(a)) / (a * a) * W +
         (a - std::sin(a)) / (a * a * a) * W * W;
}

void GyroIntegrator::reset(const Eigen::Matrix3d& bias_covariance) {
  dR_.setIdentity();
  dR_db_.setZero();
  P_.setZero();
  P_.bottomRightCorner<3, 3>() = bias_covariance;
}

void GyroIntegrator::reset_bias(const Eigen::Matrix3d& bias_covariance) {
  P_.topRightCorner<3, 3>().setZero();
  P_.bottomLeftCorner<3, 3>().setZero();
  P_.bottomRightCorner<3, 3>() = bias_covariance;
}

void GyroIntegrator::step(const Eigen::Vector3d& rate, double dt, double period_s) {
  if (!(dt > 0.0)) {
    return;
  }
  const Eigen::Vector3d phi = rate * dt;
  const Eigen::Matrix3d dRk = so3_exp(phi);
  const Eigen::Matrix3d Jr = so3_right_jacobian(phi);
  Matrix6d A = Matrix6d::Identity();
  A.topLeftCorner<3, 3>() = dRk.transpose();
  A.topRightCorner<3, 3>() = -Jr * dt;
  // The sample's white noise held for dt: variance (σ_g²/Δt_s)·dt² per axis.
  const double white = noise_density_ * noise_density_ / period_s * dt * dt;
  Matrix6d Q = Matrix6d::Zero();
  Q.topLeftCorner<3, 3>() = white * Jr * Jr.transpose();
  Q.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * (random_walk_ * random_walk_ * dt);
  P_ = A * P_ * A.transpose() + Q;
  dR_db_ = dRk.transpose() * dR_db_ - Jr * dt;
  dR_ = dR_ * dRk;
}

}  // namespace avm::fusion
