// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/dataset/dataset_recorder.h"

#include <gtest/gtest.h>

#include <memory>

#include "dataset_test_events.h"
#include "framework/runtime/offline_executor.h"

namespace avm::dataset {
namespace {

using namespace testing;

runtime::EventSource counted_source(std::vector<SensorEvent> events, int* read) {
  auto shared = std::make_shared<std::vector<SensorEvent>>(std::move(events));
  return [shared, read](SensorEvent* out) {
    if (*read >= static_cast<int>(shared->size())) {
      return false;
    }
    *out = (*shared)[(*read)++];
    return true;
  };
}

DatasetHeader two_cameras() {
  DatasetHeader h;
  h.cameras = {"front", "rear"};
  return h;
}

TEST(DatasetRecorder, MaxFramesKeepsOtherSensorsUpToTheLastFrame) {
  DatasetWriter writer(fresh_dir("recorder_cut"), two_cameras());
  RecorderOptions options;
  options.max_frames = 3;
  options.preview_frame = 1;
  options.stop_after_ns = 50'000'000;
  DatasetRecorder recorder(&writer, {"front", "rear"}, options);
  int read = 0;
  const std::vector<SensorEvent> events = drive(10);
  runtime::ReorderOptions reorder;
  reorder.reorder_window_ns = options.stop_after_ns;
  runtime::OfflineExecutor(reorder).run(recorder.limit(counted_source(events, &read)), recorder);
  EXPECT_EQ(recorder.frames(), 3);
  EXPECT_EQ(writer.counts()[Sensor::kCameras], 3);
  EXPECT_EQ(writer.counts()[Sensor::kBev], 3);
  EXPECT_EQ(writer.counts()[Sensor::kTruthImages], 3);
  EXPECT_EQ(writer.counts()[Sensor::kImu], 21);  // 1.00 .. 1.20 s at 100 Hz
  EXPECT_EQ(writer.counts()[Sensor::kGroundTruth], 11);
  EXPECT_EQ(*writer.counts().end_ns, 1'200'000'000);
  EXPECT_GT(recorder.cut_events(), 0);
  // Reading stopped at the first event after 1.25 s, long before the source's end.
  EXPECT_LT(read, static_cast<int>(events.size()) / 2);
  const PreviewFrame& preview = recorder.preview();
  EXPECT_EQ(preview.stamp_ns, 1'100'000'000);
  EXPECT_EQ(preview.cameras.size(), 2u);
  EXPECT_TRUE(preview.bev && preview.labels && preview.flare_free);
}

}  // namespace
}  // namespace avm::dataset
