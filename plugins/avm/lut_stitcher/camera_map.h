// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Where each BEV pixel's floor point appears in one fisheye camera: the geometric half of the
// stitcher's lookup table, in either of DESIGN.md §1's two configurations.
//
//   (b) extrinsics (the default): BEV pixel (u, v) -> floor point (x, y, 0) in base_link
//       (sdk::BevGeometry::base_from_pixel) -> p_cam = T_cam_base p_base -> camera model.
//   (a) homography (paper Eq. 1): per camera H maps the *undistorted image* (a virtual pinhole
//       image with camera matrix K_u and size w x h, in the camera's optical frame) onto the BEV:
//       p_bev ~ H p_u. A BEV pixel maps to p_u ~ H^-1 p_bev, then K_u^-1 p_u is a ray in the
//       optical frame, which the camera model projects. Only BEV pixels whose p_u falls inside
//       the undistorted image are valid (the calibration covers nothing else). H is known up to
//       scale, sign included: the side of the horizon that is floor is taken as the one holding
//       the bottom-centre pixel of the undistorted image (the camera looks down at the floor).
//
// Units: BEV and fisheye pixels ((0, 0) = centre of the top-left pixel), metres. Frames as
// DESIGN.md §5. compute_camera_map calls `project` from the calling thread only.
#ifndef AVM_PLUGINS_AVM_LUT_STITCHER_CAMERA_MAP_H_
#define AVM_PLUGINS_AVM_LUT_STITCHER_CAMERA_MAP_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "avm/sdk/rig.h"

namespace avm::stitch {

// Projects `count` points of the optical frame [m] (x, y, z interleaved) to fisheye pixels
// (u, v interleaved); valid[i] = 0 where the model has no pixel.
using ProjectFn =
    std::function<void(const double* p_cam, size_t count, double* uv, uint8_t* valid)>;

// Configuration (a) of one camera.
struct UndistortedHomography {
  Eigen::Matrix3d H_bev_undistorted = Eigen::Matrix3d::Identity();  // undistorted px -> BEV px
  Eigen::Matrix3d K_undistorted = Eigen::Matrix3d::Identity();      // the undistorted image's K
  int width = 0;                                                    // [px] undistorted image
  int height = 0;                                                   // [px]
};

struct CameraGeometry {
  std::string name;
  int width = 0;   // [px] fisheye image
  int height = 0;  // [px]
  ProjectFn project;
  Eigen::Isometry3d T_base_cam = Eigen::Isometry3d::Identity();  // configuration (b)
  std::optional<UndistortedHomography> homography;               // set: configuration (a)
};

// One camera's view of the BEV canvas.
struct CameraMap {
  cv::Mat coords;    // CV_32FC2: fisheye pixel (x, y) of each BEV pixel; meaningful where valid
  cv::Mat valid;     // CV_8UC1: 255 where the camera sees the floor point inside its image
  cv::Mat axis_cos;  // CV_32FC1: cosine of the angle between the point's ray and the optical axis
  // Unit direction (x, y) in base_link of the optical axis projected on the floor; zero when the
  // axis does not meet the floor.
  Eigen::Vector2d axis_on_floor = Eigen::Vector2d::Zero();
};

// Throws std::invalid_argument naming the camera when the geometry is unusable (a singular H or
// K_u, an empty size).
CameraMap compute_camera_map(const CameraGeometry& camera, const sdk::BevGeometry& bev);

}  // namespace avm::stitch

#endif  // AVM_PLUGINS_AVM_LUT_STITCHER_CAMERA_MAP_H_
