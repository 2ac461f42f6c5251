// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/run_counts.h"

#include <gtest/gtest.h>

namespace avm::runtime {
namespace {

TEST(RunCounts, SummaryListsTheSensorsThatGaveEventsInTheFixedOrder) {
  RunCounts counts;
  EXPECT_EQ(counts.summary(), "no events");
  counts[Sensor::kCameras] = SensorCounts{101, 101, 0, 0};
  counts[Sensor::kImu] = SensorCounts{2001, 1990, 10, 1};
  EXPECT_EQ(counts.summary(),
            "imu: 1990 dispatched, 11 dropped (10 not increasing, 1 late); cameras: 101 "
            "dispatched");
  EXPECT_EQ(counts[Sensor::kImu].dropped(), 11);
  RunCounts other = counts;
  EXPECT_EQ(other, counts);
  other[Sensor::kWheels].read = 1;
  EXPECT_NE(other, counts);
}

}  // namespace
}  // namespace avm::runtime
