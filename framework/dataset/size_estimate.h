// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// How many bytes a dataset will take, from what the source says before streaming
// (avm_source_info) and the rig's image sizes, so that `avm-slam simulate` can refuse before
// filling a disk. The estimate is deliberately on the high side:
//   PNG bytes per pixel: colour (BGR8) camera and BEV images kBgrBytesPerPixel (rendered
//   images carry sensor noise, which PNG cannot compress much below 3 bytes per pixel),
//   labels and flare masks kMaskBytesPerPixel (large uniform regions);
//   text bytes per row: the longest row each file can have (kImuRowBytes ...).
// With max_frames, every stream is scaled by the fraction of the image frames kept.
#ifndef AVM_FRAMEWORK_DATASET_SIZE_ESTIMATE_H_
#define AVM_FRAMEWORK_DATASET_SIZE_ESTIMATE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "avm/sdk/abi.h"

namespace avm::dataset {

inline constexpr double kBgrBytesPerPixel = 2.4;   // [B/px] colour PNG of a rendered image
inline constexpr double kGrayBytesPerPixel = 0.9;  // [B/px] grey PNG of a rendered image
inline constexpr double kMaskBytesPerPixel = 0.1;  // [B/px] labels, flare mask
inline constexpr double kImuRowBytes = 160;        // [B] 6 shortest doubles + stamp
inline constexpr double kWheelRowBytes = 110;      // [B] 4 int64 + mask + stamp
inline constexpr double kPoseLineBytes = 2 * 170;  // [B] trajectory.tum + image_poses.tum
inline constexpr double kStampRowBytes = 21;       // [B] per stamp column

struct ImageSize {
  int width = 0;   // [px]
  int height = 0;  // [px]
};

struct SizeEstimateInput {
  avm_source_info info{-1, -1, -1, -1, -1, -1, -1};
  uint32_t sensors = 0;            // avm_sensor_kind mask the source provides
  std::vector<ImageSize> cameras;  // the rig's cameras, assumed BGR8
  ImageSize bev;                   // the rig's BEV
  int64_t max_frames = 0;          // image frames to keep; 0 = all
};

struct SizeEstimate {
  bool known = false;  // false: a count the estimate needs is unknown (-1)
  double bytes = 0.0;
  int64_t frames = -1;  // image frames that will be written (camera sets, else BEV frames)
};

SizeEstimate estimate_dataset_size(const SizeEstimateInput& input);

// "1.23 GB", "456 MB", "12 kB" (powers of 1000).
std::string format_bytes(double bytes);

}  // namespace avm::dataset

#endif  // AVM_FRAMEWORK_DATASET_SIZE_ESTIMATE_H_
