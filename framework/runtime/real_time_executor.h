// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// RealTimeExecutor: replays a source in the same order as OfflineExecutor (it runs one, with a
// pacing consumer in between), paced to the wall clock: the first dispatched event goes out at
// once, and an event `d` data-nanoseconds after it goes out at wall time start + d / rate. It
// sleeps until an event is due and never dispatches early; an event that is already overdue
// (a slow consumer) goes out at once, and later events keep their own due times (no catching
// up by running faster than `rate`).
//
// The wall clock and the sleeper are injectable (WallClock) so tests run in no wall time. In
// real-time mode the host services' clock is steady time (DESIGN.md §3), not a DataClock; a
// DataClock given here is still set to the stamp being dispatched.
//
// Thread-safety: run() executes on the calling thread; one run at a time per executor.
#ifndef AVM_FRAMEWORK_RUNTIME_REAL_TIME_EXECUTOR_H_
#define AVM_FRAMEWORK_RUNTIME_REAL_TIME_EXECUTOR_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "framework/runtime/data_clock.h"
#include "framework/runtime/event_source.h"
#include "framework/runtime/offline_executor.h"
#include "framework/runtime/reorder_buffer.h"

namespace avm::runtime {

struct WallClock {
  // A monotonic clock [ns].
  std::function<int64_t()> now_ns;
  // Blocks until now_ns() >= wall_ns; may return early (the executor checks again).
  std::function<void(int64_t wall_ns)> sleep_until;

  // std::chrono::steady_clock and std::this_thread::sleep_until.
  static WallClock steady();
};

struct RealTimeOptions {
  ReorderOptions reorder;
  // Replay speed [data s per wall s]: 1 is real time, 2 twice as fast. In (0, 1000].
  double rate = 1.0;
};

// Every problem with `options`, the reorder options' included; empty when valid.
std::vector<std::string> validate(const RealTimeOptions& options);

struct RealTimeSummary {
  RunSummary run;
  // Wall-clock measurements: for timing reports only, never for outputs that determinism
  // checks compare.
  int64_t max_lateness_ns = 0;  // the most an event went out after its due time [ns]
  int64_t sleeps = 0;           // calls to sleep_until
};

class RealTimeExecutor {
 public:
  // Throws std::invalid_argument listing every problem of invalid options, or for a WallClock
  // with an empty function.
  explicit RealTimeExecutor(const RealTimeOptions& options = {},
                            WallClock wall_clock = WallClock::steady(),
                            DataClock* data_clock = nullptr);

  RealTimeSummary run(const EventSource& source, EventConsumer& consumer) const;

 private:
  RealTimeOptions options_;
  WallClock wall_clock_;
  DataClock* data_clock_;
};

}  // namespace avm::runtime

#endif  // AVM_FRAMEWORK_RUNTIME_REAL_TIME_EXECUTOR_H_
