// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/reorder_buffer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

#include "runtime_test_support.h"

namespace avm::runtime {
namespace {

using testing::Dispatched;
using ::testing::ElementsAre;
using ::testing::IsEmpty;
using testing::kMs;
using testing::kS;
using testing::LogCapture;
using testing::make_event;
using ::testing::ThrowsMessage;

// Pops whatever is ready.
std::vector<Dispatched> drain(ReorderBuffer* buffer) {
  std::vector<Dispatched> out;
  for (const SensorEvent* e = buffer->ready(); e != nullptr; e = buffer->ready()) {
    out.push_back({e->sensor, e->stamp_ns});
    buffer->pop();
  }
  return out;
}

bool push(ReorderBuffer* buffer, Sensor sensor, int64_t stamp_ns) {
  SensorEvent e = make_event(sensor, stamp_ns);
  return buffer->push(&e);
}

TEST(ReorderBuffer, EqualStampsGoInTheFixedSensorOrderWhateverTheArrivalOrder) {
  ReorderBuffer buffer;
  for (const Sensor s : {Sensor::kGroundTruth, Sensor::kCameras, Sensor::kWheels, Sensor::kImu}) {
    push(&buffer, s, kS);
  }
  EXPECT_THAT(drain(&buffer), IsEmpty());
  push(&buffer, Sensor::kImu, kS + 101 * kMs);
  EXPECT_THAT(drain(&buffer),
              ElementsAre(Dispatched{Sensor::kImu, kS}, Dispatched{Sensor::kWheels, kS},
                          Dispatched{Sensor::kCameras, kS}, Dispatched{Sensor::kGroundTruth, kS}));
}

TEST(ReorderBuffer, ReleasesAnEventOnceTheNewestStampExceedsItByTheWindow) {
  ReorderBuffer buffer;  // 0.1 s
  push(&buffer, Sensor::kImu, kS);
  push(&buffer, Sensor::kImu, kS + 100 * kMs);
  EXPECT_THAT(drain(&buffer), IsEmpty()) << "exactly the window is not more than it";
  push(&buffer, Sensor::kWheels, kS + 100 * kMs + 1);
  EXPECT_THAT(drain(&buffer), ElementsAre(Dispatched{Sensor::kImu, kS}));
  buffer.finish();
  EXPECT_THAT(drain(&buffer), ElementsAre(Dispatched{Sensor::kImu, kS + 100 * kMs},
                                          Dispatched{Sensor::kWheels, kS + 100 * kMs + 1}));
  EXPECT_TRUE(buffer.empty());
}

TEST(ReorderBuffer, PutsLateArrivalsWithinTheWindowInOrder) {
  ReorderBuffer buffer;
  push(&buffer, Sensor::kImu, kS);
  push(&buffer, Sensor::kImu, kS + 50 * kMs);
  push(&buffer, Sensor::kCameras, kS + 20 * kMs);  // 30 ms behind the newest: within 0.1 s
  push(&buffer, Sensor::kImu, kS + 200 * kMs);
  EXPECT_THAT(drain(&buffer),
              ElementsAre(Dispatched{Sensor::kImu, kS}, Dispatched{Sensor::kCameras, kS + 20 * kMs},
                          Dispatched{Sensor::kImu, kS + 50 * kMs}));
  EXPECT_EQ(buffer.counts()[Sensor::kCameras].dropped(), 0);
}

TEST(ReorderBuffer, ZeroWindowStillOrdersTiesAtTheNewestStamp) {
  ReorderBuffer buffer(ReorderOptions{0, false});
  push(&buffer, Sensor::kCameras, kS);
  EXPECT_THAT(drain(&buffer), IsEmpty()) << "an event at the newest stamp waits for its ties";
  push(&buffer, Sensor::kImu, kS);
  push(&buffer, Sensor::kImu, kS + 1);
  EXPECT_THAT(drain(&buffer),
              ElementsAre(Dispatched{Sensor::kImu, kS}, Dispatched{Sensor::kCameras, kS}));
}

TEST(ReorderBuffer, DropsStampsThatDoNotIncreaseWithOneLogLineAndCountsThem) {
  LogCapture log;
  ReorderBuffer buffer;
  EXPECT_TRUE(push(&buffer, Sensor::kImu, kS + 5 * kMs));
  EXPECT_FALSE(push(&buffer, Sensor::kImu, kS));
  EXPECT_FALSE(push(&buffer, Sensor::kImu, kS + 5 * kMs));
  EXPECT_TRUE(push(&buffer, Sensor::kWheels, kS)) << "other sensors keep their own order";
  EXPECT_THAT(log.lines(),
              ElementsAre("imu: dropped sample at 1.000000000 s: not after the previous "
                          "1.005000000 s",
                          "imu: dropped sample at 1.005000000 s: not after the previous "
                          "1.005000000 s"));
  const SensorCounts& imu = buffer.counts()[Sensor::kImu];
  EXPECT_EQ(imu.read, 3);
  EXPECT_EQ(imu.dropped_not_increasing, 2);
  EXPECT_EQ(imu.dropped_late, 0);
  EXPECT_EQ(buffer.counts()[Sensor::kWheels].dropped(), 0);
  buffer.finish();
  EXPECT_THAT(drain(&buffer),
              ElementsAre(Dispatched{Sensor::kWheels, kS}, Dispatched{Sensor::kImu, kS + 5 * kMs}));
  EXPECT_EQ(buffer.counts().summary(),
            "imu: 1 dispatched, 2 dropped (2 not increasing, 0 late); wheels: 1 dispatched");
}

TEST(ReorderBuffer, StrictStampsMakeTheDropFatalWithTheSameText) {
  LogCapture log;
  ReorderBuffer buffer(ReorderOptions{100 * kMs, true});
  push(&buffer, Sensor::kImu, kS + 5 * kMs);
  EXPECT_THAT([&] { push(&buffer, Sensor::kImu, kS); },
              ThrowsMessage<StampOrderError>(
                  "imu: dropped sample at 1.000000000 s: not after the previous 1.005000000 s"));
  EXPECT_THAT(log.lines(), IsEmpty());
}

TEST(ReorderBuffer, DropsEventsOlderThanWhatWasDispatchedBeyondTheWindow) {
  LogCapture log;
  ReorderBuffer buffer;
  push(&buffer, Sensor::kCameras, kS);
  push(&buffer, Sensor::kImu, kS + 200 * kMs);
  EXPECT_THAT(drain(&buffer), ElementsAre(Dispatched{Sensor::kCameras, kS}));
  EXPECT_FALSE(push(&buffer, Sensor::kWheels, kS - 50 * kMs));
  EXPECT_FALSE(push(&buffer, Sensor::kWheels, kS)) << "same stamp, but wheels go before cameras";
  EXPECT_TRUE(push(&buffer, Sensor::kGroundTruth, kS)) << "ground truth goes after cameras";
  EXPECT_THAT(log.lines(),
              ElementsAre("wheels: dropped sample at 0.950000000 s: arrived after cameras at "
                          "1.000000000 s had been dispatched (reorder window 0.100000000 s)",
                          "wheels: dropped sample at 1.000000000 s: arrived after cameras at "
                          "1.000000000 s had been dispatched (reorder window 0.100000000 s)"));
  EXPECT_EQ(buffer.counts()[Sensor::kWheels].dropped_late, 2);
  EXPECT_EQ(buffer.counts()[Sensor::kWheels].read, 2);

  ReorderBuffer strict(ReorderOptions{100 * kMs, true});
  push(&strict, Sensor::kCameras, kS);
  push(&strict, Sensor::kImu, kS + 200 * kMs);
  drain(&strict);
  EXPECT_THAT([&] { push(&strict, Sensor::kWheels, kS - 50 * kMs); },
              ThrowsMessage<StampOrderError>(
                  "wheels: dropped sample at 0.950000000 s: arrived after cameras at "
                  "1.000000000 s had been dispatched (reorder window 0.100000000 s)"));
}

TEST(ReorderBuffer, RejectsANegativeWindow) {
  EXPECT_THAT(validate(ReorderOptions{-1, false}),
              ElementsAre("reorder_window_ns: must be >= 0, got -1"));
  EXPECT_THAT(validate(ReorderOptions{}), IsEmpty());
  EXPECT_THAT(
      [] {
        ReorderBuffer b(ReorderOptions{-1, false});
      },
      ThrowsMessage<std::invalid_argument>(
          "invalid reorder options; reorder_window_ns: must be >= 0, got -1"));
}

}  // namespace
}  // namespace avm::runtime
