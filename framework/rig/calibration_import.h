// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Importers of common calibration files into rig cameras (DESIGN.md §4). Both formats are
// OpenCV FileStorage YAML (a "%YAML:1.0" header), so both are read with cv::FileStorage.
//
//   OpenCV fisheye (as written by cv::fisheye calibration tools for surround view):
//     camera_matrix   3×3 !!opencv-matrix        [px]
//     dist_coeffs     4 values k1..k4 (cv::fisheye)
//     resolution      [width, height]  (or image_width / image_height)        [px]
//     scale_xy        optional [sx, sy]: the undistortion camera matrix has fx·sx, fy·sy
//     shift_xy        optional [dx, dy]: ... and cx + dx, cy + dy                [px]
//     project_matrix  optional 3×3 homography, undistorted image → BEV (paper Eq. 1)
//   → model kannala_brandt with fx fy cx cy k1..k4.
//
//   CamOdoCal (model_type MEI, KANNALA_BRANDT or PINHOLE; image_width, image_height):
//     MEI             mirror_parameters: xi; distortion_parameters: k1 k2 p1 p2;
//                     projection_parameters: gamma1 gamma2 u0 v0     → model mei
//     KANNALA_BRANDT  projection_parameters: k2 k3 k4 k5 mu mv u0 v0 (k2..k5 are cv::fisheye's
//                     k1..k4)                                         → kannala_brandt
//     PINHOLE         distortion_parameters: k1 k2 p1 p2; projection_parameters: fx fy cx cy
//                                                                     → pinhole (k3 = 0)
//
// Every missing or malformed key is reported, all at once, as "<file>: <key>: <problem>".
#ifndef AVM_FRAMEWORK_RIG_CALIBRATION_IMPORT_H_
#define AVM_FRAMEWORK_RIG_CALIBRATION_IMPORT_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "avm/sdk/params.h"

namespace avm::rig {

struct ImportedCamera {
  std::string model;     // camera_model plugin: pinhole, kannala_brandt or mei
  sdk::ParamSet params;  // the model's parameters (names as the plugin declares them)
  int width = 0;         // [px]
  int height = 0;        // [px]
  // OpenCV fisheye files: the camera matrix of the "undistorted image" that the homography
  // maps from (camera_matrix with scale_xy and shift_xy applied), and the homography itself.
  std::optional<Eigen::Matrix3d> K_undistorted;
  std::optional<Eigen::Matrix3d> H_bev_undistorted;
};

class CalibrationImportError : public std::runtime_error {
 public:
  explicit CalibrationImportError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

ImportedCamera import_opencv_fisheye(const std::string& path);
ImportedCamera import_camodocal(const std::string& path);

// base_link ← camera optical frame from an extrinsic given in another tool's vehicle frame:
// T_base_cam = T_base_vehicle · T_vehicle_cam, with T_vehicle_cam = (translation [m],
// unit quaternion x y z w). Throws std::invalid_argument for a non-unit quaternion.
Eigen::Isometry3d T_base_cam_from_vehicle(const Eigen::Isometry3d& T_base_vehicle,
                                          const Eigen::Vector3d& translation_vehicle_cam,
                                          const Eigen::Quaterniond& q_vehicle_cam);

}  // namespace avm::rig

#endif  // AVM_FRAMEWORK_RIG_CALIBRATION_IMPORT_H_
