// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The homography file of configuration (a) (camera_map.h): per camera name, the paper's Eq. 1
// homography H (undistorted image -> BEV pixel), the undistortion camera matrix K_u and the
// undistorted image size. YAML:
//
//   homography_version: 1
//   cameras:
//     front:                                   # a camera name of the rig
//       H: [[h00, h01, h02], [h10, h11, h12], [h20, h21, h22]]  # 3x3 row-major (or 9 numbers)
//       K_u: [[fx, 0, cx], [0, fy, cy], [0, 0, 1]]             # 3x3 row-major (or 9 numbers)
//       size: [width, height]                  # [px] of the undistorted image
//     left: ...
//
// H maps homogeneous undistorted pixels to homogeneous BEV pixels of the rig's BEV geometry
// (scale and sign free). Every rig camera must appear; unknown keys are errors. Errors name the
// file, line:column and key path.
#ifndef AVM_PLUGINS_AVM_LUT_STITCHER_HOMOGRAPHY_FILE_H_
#define AVM_PLUGINS_AVM_LUT_STITCHER_HOMOGRAPHY_FILE_H_

#include <map>
#include <string>
#include <vector>

#include "plugins/avm/lut_stitcher/camera_map.h"

namespace avm::stitch {

// Reads `path`; returns one entry per rig camera in `camera_names` order. Throws
// std::invalid_argument listing every problem.
std::vector<UndistortedHomography> read_homography_file(
    const std::string& path, const std::vector<std::string>& camera_names);

// The same format as text, for tools and tests (17 significant digits).
std::string homography_file_text(const std::vector<std::string>& camera_names,
                                 const std::vector<UndistortedHomography>& homographies);

}  // namespace avm::stitch

#endif  // AVM_PLUGINS_AVM_LUT_STITCHER_HOMOGRAPHY_FILE_H_
