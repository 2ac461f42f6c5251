// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Which camera samples each BEV pixel, and with what blend weight.
//
// Every BEV pixel gets one owner: the ego vehicle, no camera (nothing sees it), or the camera
// that sees it best. "Best" is one of:
//   - sectors (the usual AVM rule, also the simulator's): the BEV is split into four sectors by
//     the diagonals through the ego rectangle's corners; a sector belongs to the camera whose
//     optical axis, projected on the floor, points nearest to the sector's direction. Where
//     that camera does not see the pixel, the axis_angle rule decides;
//   - axis_angle: the camera that sees the floor point closest to its optical axis.
// Per-camera region masks, when given, replace the rule (a pixel belongs to the first camera
// whose mask is nonzero there and that sees it).
// At the border between two regions, a band of `blend_width_m` is blended: in a pixel owned by
// camera a at distance d [m] from camera b's region (b seeing the pixel too), a's weight is
// 0.5 + 0.5 min(d / (blend_width_m / 2), 1) and b's is the rest; elsewhere the owner alone is
// sampled. Blend-weight images, when given, replace regions and bands: each pixel blends the
// two cameras of largest weight, normalized.
// Weights are fixed point: the owner's weight out of 256.
#ifndef AVM_PLUGINS_AVM_LUT_STITCHER_REGION_ASSIGNMENT_H_
#define AVM_PLUGINS_AVM_LUT_STITCHER_REGION_ASSIGNMENT_H_

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "avm/sdk/rig.h"
#include "plugins/avm/lut_stitcher/camera_map.h"

namespace avm::stitch {

enum class RegionRule { kSectors, kAxisAngle };

// The ego vehicle's footprint in base_link: x in [-rear_overhang_m, length_m - rear_overhang_m],
// |y| <= width_m / 2. A zero length or width: no footprint.
struct EgoRectangle {
  double length_m = 4.8;         // [m] bumper to bumper (the simulator's car: 1.0 m + 3.8 m)
  double width_m = 1.84;         // [m]
  double rear_overhang_m = 1.0;  // [m] rear bumper behind base_link (the rear axle)
  bool empty() const { return length_m <= 0.0 || width_m <= 0.0; }
};

struct RegionOptions {
  RegionRule rule = RegionRule::kSectors;
  double blend_width_m = 0.4;  // [m] full width of the blend band at a region border; 0: none
  EgoRectangle ego;
};

// Optional inputs, each a CV_8UC1 image of the BEV's size (empty: not given).
struct RegionInputs {
  cv::Mat ego_mask;  // nonzero = ego vehicle (replaces the rectangle as mask; sectors still
                     // take their diagonals from the rectangle)
  std::vector<cv::Mat> region_masks;   // one per camera, or empty
  std::vector<cv::Mat> blend_weights;  // one per camera, or empty
};

struct Regions {
  static constexpr uint8_t kNone = 255;  // no camera sees the pixel
  static constexpr uint8_t kEgo = 254;   // under the ego vehicle
  cv::Mat owner;                         // CV_8UC1: camera index, kNone or kEgo
  cv::Mat partner;       // CV_8UC1: the second camera blended in, kNone outside bands
  cv::Mat owner_weight;  // CV_16UC1: the owner's weight out of 256 (256 outside bands)
};

// Every problem with `options`, each naming its parameter key; empty when valid.
std::vector<std::string> validate_region_options(const RegionOptions& options);

// Throws std::invalid_argument when an input image has the wrong size or count.
Regions assign_regions(const std::vector<CameraMap>& maps, const sdk::BevGeometry& bev,
                       const RegionOptions& options, const RegionInputs& inputs);

}  // namespace avm::stitch

#endif  // AVM_PLUGINS_AVM_LUT_STITCHER_REGION_ASSIGNMENT_H_
