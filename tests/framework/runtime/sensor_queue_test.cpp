// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/sensor_queue.h"

#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "runtime_test_support.h"

namespace avm::runtime {
namespace {

using testing::kMs;
using testing::make_event;

TEST(SensorQueue, AcceptsOnlyStrictlyIncreasingStamps) {
  SensorQueue queue(Sensor::kImu);
  EXPECT_EQ(queue.last_stamp(), std::nullopt);
  EXPECT_TRUE(queue.accepts(-5));
  SensorEvent e = make_event(Sensor::kImu, 10);
  queue.push(&e);
  EXPECT_EQ(queue.last_stamp(), 10);
  EXPECT_FALSE(queue.accepts(10));
  EXPECT_FALSE(queue.accepts(9));
  EXPECT_TRUE(queue.accepts(11));
  queue.pop();
  EXPECT_FALSE(queue.accepts(10)) << "popping does not forget the last stamp";
}

TEST(SensorQueue, KeepsFifoOrderAcrossWrapAroundAndGrowth) {
  SensorQueue queue(Sensor::kWheels);
  std::vector<int64_t> out;
  int64_t stamp = 0;
  // Interleave pushes and pops so that the ring wraps, then grows while wrapped.
  for (int round = 0; round < 6; ++round) {
    for (int i = 0; i < 5 + 3 * round; ++i) {
      SensorEvent e = make_event(Sensor::kWheels, ++stamp);
      queue.push(&e);
    }
    for (int i = 0; i < 4; ++i) {
      out.push_back(queue.front().stamp_ns);
      queue.pop();
    }
  }
  while (!queue.empty()) {
    out.push_back(queue.front().stamp_ns);
    queue.pop();
  }
  ASSERT_EQ(static_cast<int64_t>(out.size()), stamp);
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i], static_cast<int64_t>(i + 1));
  }
}

TEST(SensorQueue, HandsBackRecycledImageBuffersInASteadyStream) {
  SensorQueue queue(Sensor::kCameras);
  SensorEvent incoming;
  int recycled = 0;
  for (int i = 0; i < 100; ++i) {
    const SensorEvent fresh =
        make_event(Sensor::kCameras, int64_t{i} * 100 * kMs, static_cast<uint8_t>(i));
    // What a source does: fill the event it is handed, reusing the buffers it already holds.
    const bool has_buffer = incoming.images.size() == 1 && incoming.images[0].width() == 2;
    const uint8_t* before = has_buffer ? incoming.images[0].row(0) : nullptr;
    incoming.sensor = fresh.sensor;
    incoming.stamp_ns = fresh.stamp_ns;
    incoming.images.resize(1);
    incoming.images[0].assign(fresh.images[0].view());
    if (has_buffer) {
      EXPECT_EQ(incoming.images[0].row(0), before) << "event " << i << " reallocated";
      ++recycled;
    }
    queue.push(&incoming);
    if (queue.size() > 3) {
      EXPECT_EQ(queue.front().images[0].row(0)[0], static_cast<uint8_t>(i - 3));
      queue.pop();
    }
  }
  // Only the first fill and the fills after the 8 pushes into never-used slots (the ring holds
  // 8) found no buffer to reuse.
  EXPECT_EQ(recycled, 100 - 1 - 8);
}

TEST(SensorQueue, OtherSensorsLeaveTheImageBuffersWithTheCaller) {
  SensorQueue queue(Sensor::kImu);
  SensorEvent incoming = make_event(Sensor::kCameras, 0, 9);  // buffers from an earlier set
  const uint8_t* buffer = incoming.images[0].row(0);
  for (int i = 1; i <= 20; ++i) {
    incoming.sensor = Sensor::kImu;
    incoming.stamp_ns = i;
    incoming.imu.gyro[2] = i;
    queue.push(&incoming);
    ASSERT_EQ(incoming.images.size(), 1u);
    EXPECT_EQ(incoming.images[0].row(0), buffer);
  }
  EXPECT_EQ(queue.front().imu.gyro[2], 1.0);
  EXPECT_TRUE(queue.front().images.empty());
}

}  // namespace
}  // namespace avm::runtime
