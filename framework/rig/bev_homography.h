// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The paper's Eq. 1 form of a camera's calibration, and its extrinsics.
//
// A surround-view calibration often stores, per camera, the homography H that maps the
// camera's *undistorted image* (a virtual pinhole image with camera matrix K_u, same optical
// frame as the camera) onto the BEV: p_bev ~ H · p_u. For a point (x, y, 0) on the floor of
// base_link,
//   p_u   ~ K_u · [r1 r2 t] · (x, y, 1)ᵀ        with T_cam_base = [R | t], R = [r1 r2 r3],
//   p_bev =  A  · (x, y, 1)ᵀ                     A = [[0, -1/m, c_u], [-1/m, 0, c_v], [0, 0, 1]]
// (DESIGN.md §5: u = c_u - y/m, v = c_v - x/m), so H ~ A · (K_u [r1 r2 t])⁻¹. Conversely
// K_u⁻¹ H⁻¹ A = λ [r1 r2 t]: |λ| from the unit columns, its sign from the camera being above
// the floor, r3 = r1 × r2, and the nearest rotation by SVD (H carries measurement noise).
#ifndef AVM_FRAMEWORK_RIG_BEV_HOMOGRAPHY_H_
#define AVM_FRAMEWORK_RIG_BEV_HOMOGRAPHY_H_

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "framework/rig/bev_geometry.h"

namespace avm::rig {

// The floor (z = 0 in base_link, metres) → BEV pixel map A above.
Eigen::Matrix3d bev_from_floor(const BevGeometry& bev);

// H (undistorted image → BEV), normalized to H(2, 2) = 1. Throws std::invalid_argument when
// the camera does not see the floor plane (it contains the optical centre's projection).
Eigen::Matrix3d homography_from_extrinsics(const Eigen::Isometry3d& T_base_cam,
                                           const Eigen::Matrix3d& K_undistorted,
                                           const BevGeometry& bev);

struct ExtrinsicsFromHomography {
  Eigen::Isometry3d T_base_cam = Eigen::Isometry3d::Identity();
  // How far the homography's rotation part was from a rotation before projecting onto one:
  // |‖λ r1‖ − ‖λ r2‖| / mean and |r1 · r2| (both 0 for an exact homography).
  double column_norm_mismatch = 0.0;
  double column_orthogonality = 0.0;
};

// T_base_cam from H and K_u. Throws std::invalid_argument for a singular H.
ExtrinsicsFromHomography extrinsics_from_homography(const Eigen::Matrix3d& H_bev_undistorted,
                                                    const Eigen::Matrix3d& K_undistorted,
                                                    const BevGeometry& bev);

}  // namespace avm::rig

#endif  // AVM_FRAMEWORK_RIG_BEV_HOMOGRAPHY_H_
