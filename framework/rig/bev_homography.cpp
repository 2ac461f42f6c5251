// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/rig/bev_homography.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>

namespace avm::rig {

Eigen::Matrix3d bev_from_floor(const BevGeometry& bev) {
  const double s = 1.0 / bev.metres_per_pixel;
  Eigen::Matrix3d A;
  A << 0.0, -s, bev.base_link_px.x(), -s, 0.0, bev.base_link_px.y(), 0.0, 0.0, 1.0;
  return A;
}

Eigen::Matrix3d homography_from_extrinsics(const Eigen::Isometry3d& T_base_cam,
                                           const Eigen::Matrix3d& K_undistorted,
                                           const BevGeometry& bev) {
  const Eigen::Isometry3d T_cam_base = T_base_cam.inverse();
  Eigen::Matrix3d G;  // floor (x, y, 1) → undistorted pixel, up to scale
  G.col(0) = T_cam_base.linear().col(0);
  G.col(1) = T_cam_base.linear().col(1);
  G.col(2) = T_cam_base.translation();
  G = K_undistorted * G;
  Eigen::FullPivLU<Eigen::Matrix3d> lu(G);
  if (!lu.isInvertible()) {
    throw std::invalid_argument(
        "homography_from_extrinsics: the camera's optical centre lies on the floor plane");
  }
  Eigen::Matrix3d H = bev_from_floor(bev) * lu.inverse();
  return H / H(2, 2);
}

ExtrinsicsFromHomography extrinsics_from_homography(const Eigen::Matrix3d& H_bev_undistorted,
                                                    const Eigen::Matrix3d& K_undistorted,
                                                    const BevGeometry& bev) {
  Eigen::FullPivLU<Eigen::Matrix3d> lu(H_bev_undistorted);
  if (!lu.isInvertible()) {
    throw std::invalid_argument("extrinsics_from_homography: the homography is singular");
  }
  Eigen::Matrix3d M = K_undistorted.inverse() * lu.inverse() * bev_from_floor(bev);
  const double n1 = M.col(0).norm(), n2 = M.col(1).norm();
  double lambda = 2.0 / (n1 + n2);
  // ±λ give the same homography; the right one puts the camera above the floor. The camera
  // centre is -Rᵀ t, whose height is -r3 · t with r3 = r1 × r2 (unchanged by the sign).
  if (-M.col(0).cross(M.col(1)).dot(M.col(2)) < 0.0) lambda = -lambda;
  M *= lambda;
  ExtrinsicsFromHomography out;
  out.column_norm_mismatch = std::abs(n1 - n2) / (0.5 * (n1 + n2));
  out.column_orthogonality = std::abs(M.col(0).normalized().dot(M.col(1).normalized()));

  Eigen::Matrix3d R;
  R.col(0) = M.col(0);
  R.col(1) = M.col(1);
  R.col(2) = M.col(0).cross(M.col(1));
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  Eigen::Isometry3d T_cam_base = Eigen::Isometry3d::Identity();
  T_cam_base.linear() = svd.matrixU() * D * svd.matrixV().transpose();
  T_cam_base.translation() = M.col(2);
  out.T_base_cam = T_cam_base.inverse();
  return out;
}

}  // namespace avm::rig
