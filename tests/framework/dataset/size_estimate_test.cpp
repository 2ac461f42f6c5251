// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/dataset/size_estimate.h"

#include <gtest/gtest.h>

namespace avm::dataset {
namespace {

SizeEstimateInput paper_drive() {
  SizeEstimateInput in;
  in.info = {0, 600'000'000'000, 6000, 6000, 120'000, 30'000, 60'000};
  in.sensors = AVM_SENSOR_CAMERAS | AVM_SENSOR_BEV | AVM_SENSOR_IMU | AVM_SENSOR_WHEELS |
               AVM_SENSOR_GROUND_TRUTH | AVM_SENSOR_TRUTH_IMAGES;
  in.cameras.assign(4, ImageSize{1280, 960});
  in.bev = {1354, 1632};
  return in;
}

TEST(SizeEstimate, CountsEveryStreamOfAPaperScaleDrive) {
  const SizeEstimate e = estimate_dataset_size(paper_drive());
  ASSERT_TRUE(e.known);
  EXPECT_EQ(e.frames, 6000);
  const double bev_px = 1354.0 * 1632.0;
  const double per_frame = 4 * 1280 * 960 * kBgrBytesPerPixel + 5 * kStampRowBytes +
                           (kStampRowBytes + kBgrBytesPerPixel * bev_px) +
                           (kStampRowBytes + (kBgrBytesPerPixel + 2 * kMaskBytesPerPixel) * bev_px);
  const double expected =
      6000 * per_frame + 120'000 * kImuRowBytes + 30'000 * kWheelRowBytes + 60'000 * kPoseLineBytes;
  EXPECT_DOUBLE_EQ(e.bytes, expected);
  EXPECT_EQ(format_bytes(e.bytes), "137 GB");  // 4 × 1280 × 960 cameras dominate
}

TEST(SizeEstimate, MaxFramesScalesEveryStream) {
  SizeEstimateInput in = paper_drive();
  const double all = estimate_dataset_size(in).bytes;
  in.max_frames = 600;
  const SizeEstimate e = estimate_dataset_size(in);
  EXPECT_EQ(e.frames, 600);
  EXPECT_NEAR(e.bytes, all / 10, 1e-6 * all);
}

TEST(SizeEstimate, UnknownCountsAreSaid) {
  SizeEstimateInput in = paper_drive();
  in.info.imu_samples = -1;
  EXPECT_FALSE(estimate_dataset_size(in).known);
  in.info.camera_frames = -1;
  in.max_frames = 10;
  const SizeEstimate e = estimate_dataset_size(in);
  EXPECT_FALSE(e.known);
  EXPECT_EQ(e.frames, 10);
}

}  // namespace
}  // namespace avm::dataset
