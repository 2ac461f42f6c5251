// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// OfflineExecutor: the deterministic executor of an offline run. It pulls events from an
// EventSource as fast as the consumer takes them and dispatches them to an EventConsumer in
// global dispatch order (ReorderBuffer: earlier stamp first, equal stamps in the fixed sensor
// order of sensor_event.h, a reorder window in data time). Nothing it does depends on the wall
// clock or on threads, so identical input gives an identical dispatched sequence and identical
// counts (DESIGN.md §5 "Determinism").
//
// The optional DataClock is set to each event's stamp before the event is consumed: the host
// services' clock of an offline run.
//
// Thread-safety: run() executes on the calling thread; one run at a time per executor.
#ifndef AVM_FRAMEWORK_RUNTIME_OFFLINE_EXECUTOR_H_
#define AVM_FRAMEWORK_RUNTIME_OFFLINE_EXECUTOR_H_

#include <cstdint>
#include <optional>

#include "framework/runtime/data_clock.h"
#include "framework/runtime/event_source.h"
#include "framework/runtime/reorder_buffer.h"
#include "framework/runtime/run_counts.h"

namespace avm::runtime {

struct RunSummary {
  RunCounts counts;
  std::optional<int64_t> first_stamp_ns;  // of the first dispatched event; none if none was
  std::optional<int64_t> last_stamp_ns;   // of the last dispatched event
};

class OfflineExecutor {
 public:
  // Throws std::invalid_argument listing every problem of invalid options.
  explicit OfflineExecutor(const ReorderOptions& options = {}, DataClock* clock = nullptr);

  // Runs until the source ends and every event is dispatched. Exceptions from the source,
  // from strict stamp checks (StampOrderError) and from the consumer propagate.
  RunSummary run(const EventSource& source, EventConsumer& consumer) const;

  const ReorderOptions& options() const { return options_; }

 private:
  ReorderOptions options_;
  DataClock* clock_;
};

}  // namespace avm::runtime

#endif  // AVM_FRAMEWORK_RUNTIME_OFFLINE_EXECUTOR_H_
