// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/mapping/constraints.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

#include "framework/rig/sdk_rig.h"

namespace avm::mapping {

void throw_if_invalid(const std::vector<std::string>& problems) {
  if (problems.empty()) {
    return;
  }
  std::string message = problems.front();
  for (size_t i = 1; i < problems.size(); ++i) message += "; " + problems[i];
  throw std::invalid_argument(message);
}

Pose2d planar_pose(const Eigen::Isometry3d& T) {
  return {T.translation().x(), T.translation().y(),
          backend::wrap_angle(std::atan2(T.linear()(1, 0), T.linear()(0, 0)))};
}

void append_transformed(const std::vector<avm_point>& points, const Pose2d& T,
                        std::vector<avm_point>* out) {
  const double c = std::cos(T.theta);
  const double s = std::sin(T.theta);
  for (const avm_point& p : points) {
    avm_point q = p;
    q.x = static_cast<float>(T.x + c * p.x - s * p.y);
    q.y = static_cast<float>(T.y + s * p.x + c * p.y);
    out->push_back(q);
  }
}

Eigen::Isometry3d isometry_of(const Pose2d& T) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::AngleAxisd(T.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  out.translation() = Eigen::Vector3d(T.x, T.y, 0.0);
  return out;
}

Eigen::Matrix3d information_of(const Eigen::Matrix3d& covariance) {
  if (!covariance.allFinite()) {
    throw std::invalid_argument("covariance has a non-finite entry");
  }
  const Eigen::Matrix3d symmetric = 0.5 * (covariance + covariance.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(symmetric);
  if (eigen.eigenvalues().minCoeff() < -1e-12 * std::max(1.0, eigen.eigenvalues().maxCoeff())) {
    throw std::invalid_argument("covariance is not positive semi-definite");
  }
  const Eigen::Vector3d floor(kMinSigmaM * kMinSigmaM, kMinSigmaM * kMinSigmaM,
                              kMinSigmaRad * kMinSigmaRad);
  const Eigen::Matrix3d information = (symmetric + floor.asDiagonal().toDenseMatrix()).inverse();
  return 0.5 * (information + information.transpose());
}

RelativeConstraint tracking_constraint(const Pose2d& T_odom_from, const Pose2d& T_odom_to,
                                       const Eigen::Matrix3d& covariance) {
  return {backend::compose(backend::inverse(T_odom_from), T_odom_to), information_of(covariance)};
}

std::optional<RelativeConstraint> kinematic_constraint(const avm_preintegration& preintegration) {
  const bool translation = (preintegration.observed & AVM_PREINTEGRATION_TRANSLATION) != 0;
  const bool rotation = (preintegration.observed & AVM_PREINTEGRATION_ROTATION) != 0;
  if (!translation && !rotation) {
    return std::nullopt;
  }
  const avm_pose& p = preintegration.T_from_to;
  const Eigen::Quaterniond q(p.rotation_xyzw[3], p.rotation_xyzw[0], p.rotation_xyzw[1],
                             p.rotation_xyzw[2]);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.translation[0], p.translation[1], p.translation[2]);
  Eigen::Matrix3d covariance = rig::planar_covariance(preintegration.covariance);
  // An unobserved part's variance is not to be used (abi.h): decouple it and weigh it by
  // kUnobservedInformation instead.
  for (int i = 0; i < 3; ++i) {
    const bool observed = i < 2 ? translation : rotation;
    if (!observed) {
      covariance.row(i).setZero();
      covariance.col(i).setZero();
      covariance(i, i) = 1.0 / kUnobservedInformation;
    }
  }
  return RelativeConstraint{planar_pose(T), information_of(covariance)};
}

Eigen::Matrix3d tracking_information(const MappingKeyframe& keyframe, bool kinematic_constraints) {
  if (!keyframe.tracking) {
    throw std::invalid_argument("keyframe " + std::to_string(keyframe.id) +
                                " has no tracking constraint");
  }
  const Eigen::Matrix3d& tracked = keyframe.tracking->information;
  if (kinematic_constraints || !keyframe.kinematic) {
    return tracked;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(tracked);
  Eigen::Matrix3d projector = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    if (eigen.eigenvalues()(i) < kUnmeasuredTrackingInformation) {
      projector += eigen.eigenvectors().col(i) * eigen.eigenvectors().col(i).transpose();
    }
  }
  const Eigen::Matrix3d filled = tracked + projector * keyframe.kinematic->information * projector;
  return 0.5 * (filled + filled.transpose());
}

Eigen::Matrix3d compose_covariance(const Eigen::Matrix3d& covariance_ab, const Pose2d& T_b_c,
                                   const Eigen::Matrix3d& covariance_bc) {
  const Pose2d inv = backend::inverse(T_b_c);
  const double c = std::cos(inv.theta);
  const double s = std::sin(inv.theta);
  Eigen::Matrix3d adjoint;
  adjoint << c, -s, inv.y, s, c, -inv.x, 0.0, 0.0, 1.0;
  return adjoint * covariance_ab * adjoint.transpose() + covariance_bc;
}

}  // namespace avm::mapping
