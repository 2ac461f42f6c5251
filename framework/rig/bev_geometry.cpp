// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/rig/bev_geometry.h"

namespace avm::rig {

Eigen::Vector2d BevGeometry::base_from_pixel(const Eigen::Vector2d& uv) const {
  return {-(uv.y() - base_link_px.y()) * metres_per_pixel,
          -(uv.x() - base_link_px.x()) * metres_per_pixel};
}

Eigen::Vector2d BevGeometry::pixel_from_base(const Eigen::Vector2d& xy) const {
  return {base_link_px.x() - xy.y() / metres_per_pixel,
          base_link_px.y() - xy.x() / metres_per_pixel};
}

Eigen::Matrix3d BevGeometry::K() const {
  Eigen::Matrix3d k;
  k << 1.0 / metres_per_pixel, 0.0, base_link_px.x(),  //
      0.0, 1.0 / metres_per_pixel, base_link_px.y(),   //
      0.0, 0.0, 1.0;
  return k;
}

Eigen::Isometry3d BevGeometry::T_base_bev() const {
  Eigen::Matrix3d R_base_bev;
  // Columns: the optical x (vehicle's right), y (rear) and z (down) axes in base_link.
  R_base_bev << 0.0, -1.0, 0.0,  //
      -1.0, 0.0, 0.0,            //
      0.0, 0.0, -1.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R_base_bev;
  T.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  return T;
}

bool operator==(const BevGeometry& a, const BevGeometry& b) {
  return a.width_px == b.width_px && a.height_px == b.height_px &&
         a.metres_per_pixel == b.metres_per_pixel && a.base_link_px == b.base_link_px;
}

}  // namespace avm::rig
