// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/dataset/size_estimate.h"

#include <algorithm>
#include <cstdio>

namespace avm::dataset {

SizeEstimate estimate_dataset_size(const SizeEstimateInput& in) {
  const avm_source_info& info = in.info;
  const bool cameras = (in.sensors & AVM_SENSOR_CAMERAS) != 0;
  const bool bev = (in.sensors & AVM_SENSOR_BEV) != 0;
  const bool truth_images = (in.sensors & AVM_SENSOR_TRUTH_IMAGES) != 0;
  SizeEstimate out;
  const int64_t all_frames = cameras ? info.camera_frames : bev ? info.bev_frames : 0;
  if (all_frames < 0) {
    out.frames = in.max_frames > 0 ? in.max_frames : -1;
    return out;
  }
  out.frames = in.max_frames > 0 ? std::min(in.max_frames, all_frames) : all_frames;
  const double kept = all_frames == 0 ? 1.0 : static_cast<double>(out.frames) / all_frames;
  out.known = true;
  const auto count = [&](uint32_t sensor, int64_t n) {
    if ((in.sensors & sensor) == 0) {
      return 0.0;
    }
    out.known = out.known && n >= 0;
    return static_cast<double>(std::max<int64_t>(n, 0)) * kept;
  };
  double camera_set = kStampRowBytes * (1.0 + in.cameras.size());
  for (const ImageSize& c : in.cameras) {
    camera_set += kBgrBytesPerPixel * c.width * c.height;
  }
  const double bev_px = static_cast<double>(in.bev.width) * in.bev.height;
  out.bytes += count(AVM_SENSOR_CAMERAS, info.camera_frames) * camera_set;
  out.bytes +=
      count(AVM_SENSOR_BEV, info.bev_frames) * (kStampRowBytes + kBgrBytesPerPixel * bev_px);
  out.bytes += count(AVM_SENSOR_IMU, info.imu_samples) * kImuRowBytes;
  out.bytes += count(AVM_SENSOR_WHEELS, info.wheel_samples) * kWheelRowBytes;
  out.bytes += count(AVM_SENSOR_GROUND_TRUTH, info.truth_poses) * kPoseLineBytes;
  if (truth_images) {
    // One truth-image set per BEV frame (or per camera set when the source renders no BEV).
    const int64_t sets = bev ? info.bev_frames : info.camera_frames;
    out.bytes += count(AVM_SENSOR_TRUTH_IMAGES, sets) *
                 (kStampRowBytes + (kBgrBytesPerPixel + 2 * kMaskBytesPerPixel) * bev_px);
  }
  return out;
}

std::string format_bytes(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB"};
  int unit = 0;
  while (bytes >= 1000.0 && unit < 5) {
    bytes /= 1000.0;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, unit == 0 ? "%.0f %s" : "%.3g %s", bytes, units[unit]);
  return text;
}

}  // namespace avm::dataset
