// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/real_time_executor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "runtime_test_support.h"

namespace avm::runtime {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;
using testing::kMs;
using testing::kS;
using testing::make_event;
using testing::RecordingConsumer;
using ::testing::ThrowsMessage;
using testing::vector_source;

// A wall clock that only moves when slept on (or when a test advances it). With `early_by`,
// every other sleep wakes that much before the requested time, as a spurious wake-up would.
struct FakeWall {
  int64_t now = 42 * kS;
  int64_t early_by = 0;
  bool woke_early = false;
  std::vector<int64_t> sleeps;

  WallClock clock() {
    WallClock c;
    c.now_ns = [this] { return now; };
    c.sleep_until = [this](int64_t wall_ns) {
      sleeps.push_back(wall_ns);
      woke_early = early_by > 0 && !woke_early;
      now = std::max(now, woke_early ? wall_ns - early_by : wall_ns);
    };
    return c;
  }
};

// IMU every 10 ms from 1 s to 1.1 s and a camera set at 1.05 s that arrives 20 ms late.
std::vector<SensorEvent> stream() {
  std::vector<SensorEvent> events;
  for (int64_t t = kS; t <= kS + 100 * kMs; t += 10 * kMs) {
    events.push_back(make_event(Sensor::kImu, t));
    if (t == kS + 70 * kMs) {
      events.push_back(make_event(Sensor::kCameras, kS + 50 * kMs));
    }
  }
  return events;
}

struct Paced {
  std::vector<testing::Dispatched> order;
  std::vector<int64_t> wall;  // when each event was consumed
};

Paced run_paced(FakeWall* wall, double rate, int64_t camera_work_ns = 0) {
  Paced out;
  RecordingConsumer consumer;
  consumer.on_event = [&](const SensorEvent& e) {
    out.wall.push_back(wall->now);
    if (e.sensor == Sensor::kCameras) {
      wall->now += camera_work_ns;  // a slow front-end
    }
  };
  RealTimeOptions options;
  options.rate = rate;
  RealTimeExecutor(options, wall->clock()).run(vector_source(stream()), consumer);
  out.order = consumer.order;
  return out;
}

TEST(RealTimeExecutor, ReplaysTheOfflineOrderPacedToTheWallClock) {
  RecordingConsumer offline;
  OfflineExecutor().run(vector_source(stream()), offline);

  FakeWall wall;
  const int64_t start = wall.now;
  const Paced paced = run_paced(&wall, 1.0);
  EXPECT_EQ(paced.order, offline.order);
  ASSERT_EQ(paced.wall.size(), paced.order.size());
  for (size_t i = 0; i < paced.order.size(); ++i) {
    EXPECT_EQ(paced.wall[i], start + (paced.order[i].stamp_ns - kS)) << i;
  }
  // One sleep per distinct stamp after the first: the camera set shares 1.05 s with the IMU.
  EXPECT_EQ(paced.order.size(), 12u);
  EXPECT_EQ(wall.sleeps.size(), 10u);
}

TEST(RealTimeExecutor, RateScalesTheWallTime) {
  FakeWall wall;
  const int64_t start = wall.now;
  const Paced paced = run_paced(&wall, 2.0);
  for (size_t i = 0; i < paced.order.size(); ++i) {
    EXPECT_EQ(paced.wall[i], start + (paced.order[i].stamp_ns - kS) / 2) << i;
  }
}

TEST(RealTimeExecutor, OverdueEventsGoOutAtOnceAndLaterOnesKeepTheirDueTime) {
  FakeWall wall;
  const int64_t start = wall.now;
  // The camera set at 1.05 s takes 25 ms of wall time: the IMU at 1.06 s and 1.07 s are
  // overdue (go out at once), the one at 1.08 s is not (waits for its due time).
  const Paced paced = run_paced(&wall, 1.0, 25 * kMs);
  std::vector<int64_t> late;
  for (size_t i = 0; i < paced.order.size(); ++i) {
    const int64_t due = start + (paced.order[i].stamp_ns - kS);
    EXPECT_GE(paced.wall[i], due) << "event " << i << " went out early";
    late.push_back(paced.wall[i] - due);
  }
  EXPECT_THAT(late, ElementsAre(0, 0, 0, 0, 0, 0, 0, 15 * kMs, 5 * kMs, 0, 0, 0));
}

TEST(RealTimeExecutor, SleepsAgainAfterAnEarlyWakeUp) {
  FakeWall wall;
  wall.early_by = 3 * kMs;
  const int64_t start = wall.now;
  const Paced paced = run_paced(&wall, 1.0);
  for (size_t i = 0; i < paced.order.size(); ++i) {
    EXPECT_GE(paced.wall[i], start + (paced.order[i].stamp_ns - kS)) << i;
  }
  EXPECT_EQ(wall.sleeps.size(), 20u) << "each due time: woke early once, slept again";
}

TEST(RealTimeExecutor, ReportsLatenessAndCounts) {
  FakeWall wall;
  RecordingConsumer consumer;
  consumer.on_event = [&](const SensorEvent& e) {
    if (e.sensor == Sensor::kCameras) {
      wall.now += 25 * kMs;
    }
  };
  const RealTimeSummary summary =
      RealTimeExecutor({}, wall.clock()).run(vector_source(stream()), consumer);
  EXPECT_EQ(summary.max_lateness_ns, 15 * kMs);
  EXPECT_EQ(summary.run.counts[Sensor::kImu].dispatched, 11);
  EXPECT_EQ(summary.run.counts[Sensor::kCameras].dispatched, 1);
}

TEST(RealTimeExecutor, RejectsBadOptions) {
  RealTimeOptions options;
  options.rate = 0.0;
  options.reorder.reorder_window_ns = -5;
  EXPECT_THAT(validate(options), ElementsAre("reorder_window_ns: must be >= 0, got -5",
                                             "rate: must be in (0, 1000], got 0"));
  EXPECT_THAT(validate(RealTimeOptions{}), IsEmpty());
  EXPECT_THAT([&] { RealTimeExecutor executor(options); },
              ThrowsMessage<std::invalid_argument>(
                  "invalid real-time options; reorder_window_ns: must be >= 0, got -5; rate: "
                  "must be in (0, 1000], got 0"));
  EXPECT_THROW(RealTimeExecutor(RealTimeOptions{}, WallClock{}), std::invalid_argument);
}

TEST(RealTimeExecutor, SteadyClockPacesForReal) {
  // 30 ms of data at rate 1 takes at least 30 ms of wall time.
  std::vector<SensorEvent> events;
  for (int64_t t = 0; t <= 30 * kMs; t += 10 * kMs) {
    events.push_back(make_event(Sensor::kImu, t));
  }
  const WallClock steady = WallClock::steady();
  RecordingConsumer consumer;
  const int64_t begin = steady.now_ns();
  RealTimeExecutor().run(vector_source(events), consumer);
  EXPECT_GE(steady.now_ns() - begin, 30 * kMs);
  EXPECT_EQ(consumer.order.size(), 4u);
}

}  // namespace
}  // namespace avm::runtime
