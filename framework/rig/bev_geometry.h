// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The bird's-eye-view image and its virtual camera (DESIGN.md §5, paper Eq. 3 and 4).
//
// The virtual BEV camera looks straight down from 1 m above base_link with
//   K = [[1/m, 0, c_u], [0, 1/m, c_v], [0, 0, 1]],   m metres per pixel, (c_u, c_v) = base_link_px.
// BEV u points to the vehicle's right (-y of base_link), v to the rear (-x). Pixels: (0, 0) is
// the centre of the top-left pixel (OpenCV). So a floor point (x, y) in base_link [m] is at
//   u = c_u - y / m,   v = c_v - x / m.
// The paper's BEV is 1354 x 1632 px over 14.25 x 17.18 m: m = 0.010524.
#ifndef AVM_FRAMEWORK_RIG_BEV_GEOMETRY_H_
#define AVM_FRAMEWORK_RIG_BEV_GEOMETRY_H_

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace avm::rig {

struct BevGeometry {
  int width_px = 1354;                 // [px]
  int height_px = 1632;                // [px]
  double metres_per_pixel = 0.010524;  // [m/px]
  // The pixel of base_link's origin [px]; the rig loader defaults it to the image centre.
  Eigen::Vector2d base_link_px{676.5, 815.5};

  // The floor point (x, y) in base_link [m] seen at BEV pixel uv [px].
  Eigen::Vector2d base_from_pixel(const Eigen::Vector2d& uv) const;
  // The BEV pixel [px] of floor point (x, y) in base_link [m].
  Eigen::Vector2d pixel_from_base(const Eigen::Vector2d& xy) const;

  // The virtual BEV camera's matrix K (row-major as written above).
  Eigen::Matrix3d K() const;
  // Its optical frame (z down, x to the vehicle's right, y to the rear) in base_link, 1 m above
  // the floor over base_link: T_base_bev · (K⁻¹ [u, v, 1]ᵀ · 1 m) is the floor point (z = 0).
  Eigen::Isometry3d T_base_bev() const;

  double width_m() const { return width_px * metres_per_pixel; }    // across, along y [m]
  double height_m() const { return height_px * metres_per_pixel; }  // along x [m]
};

bool operator==(const BevGeometry& a, const BevGeometry& b);

}  // namespace avm::rig

#endif  // AVM_FRAMEWORK_RIG_BEV_GEOMETRY_H_
