// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/fusion/core/planar_pose.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <string>

#include "avm/sdk/status.h"

namespace avm::fusion {

Eigen::Matrix3d compose_covariance(const Pose2& a, const Eigen::Matrix3d& P_a, const Pose2& d,
                                   const Eigen::Matrix3d& P_d) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  const double rx = c * d.x - s * d.y, ry = s * d.x + c * d.y;
  Eigen::Matrix3d Ja = Eigen::Matrix3d::Identity();
  Ja(0, 2) = -ry;
  Ja(1, 2) = rx;
  Eigen::Matrix3d Jd = Eigen::Matrix3d::Identity();
  Jd.topLeftCorner<2, 2>() << c, -s, s, c;
  return Ja * P_a * Ja.transpose() + Jd * P_d * Jd.transpose();
}

avm_pose to_avm_pose(const Pose2& p, double roll, double pitch) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  avm_pose out{};
  out.translation[0] = p.x;
  out.translation[1] = p.y;
  out.translation[2] = 0.0;
  out.rotation_xyzw[0] = q.x();
  out.rotation_xyzw[1] = q.y();
  out.rotation_xyzw[2] = q.z();
  out.rotation_xyzw[3] = q.w();
  return out;
}

Pose2 from_avm_pose(const avm_pose& pose, const char* what) {
  for (double v : pose.translation) {
    if (!std::isfinite(v)) {
      throw sdk::invalid_argument(std::string(what) + ": translation is not finite");
    }
  }
  const double* q = pose.rotation_xyzw;
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-6) {
    throw sdk::invalid_argument(std::string(what) + ": rotation quaternion has norm " +
                                std::to_string(norm) + ", expected 1");
  }
  const Eigen::Quaterniond r(q[3], q[0], q[1], q[2]);
  const Eigen::Vector3d x_axis = r * Eigen::Vector3d::UnitX();
  return {pose.translation[0], pose.translation[1], std::atan2(x_axis.y(), x_axis.x())};
}

avm_covariance to_avm_covariance(const Eigen::Matrix3d& P, double z_variance,
                                 double tilt_variance) {
  avm_covariance out{};
  const int index[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      out.m[index[r] * 6 + index[c]] = 0.5 * (P(r, c) + P(c, r));
    }
  }
  out.m[2 * 6 + 2] = z_variance;
  out.m[3 * 6 + 3] = tilt_variance;
  out.m[4 * 6 + 4] = tilt_variance;
  return out;
}

Eigen::Matrix3d planar_block(const avm_covariance& covariance, const char* what) {
  const int index[3] = {0, 1, 5};
  Eigen::Matrix3d P;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      P(r, c) = covariance.m[index[r] * 6 + index[c]];
      if (!std::isfinite(P(r, c))) {
        throw sdk::invalid_argument(std::string(what) + ": covariance is not finite");
      }
    }
  }
  if ((P - P.transpose()).cwiseAbs().maxCoeff() > 1e-9 * P.cwiseAbs().maxCoeff()) {
    throw sdk::invalid_argument(std::string(what) + ": covariance (x, y, rz) is not symmetric");
  }
  if (Eigen::LLT<Eigen::Matrix3d>(P).info() != Eigen::Success) {
    throw sdk::invalid_argument(std::string(what) +
                                ": covariance (x, y, rz) is not positive definite");
  }
  return P;
}

}  // namespace avm::fusion
