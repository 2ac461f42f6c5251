// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/offline_executor.h"

namespace avm::runtime {

OfflineExecutor::OfflineExecutor(const ReorderOptions& options, DataClock* clock)
    : options_(ReorderBuffer(options).options()), clock_(clock) {}

RunSummary OfflineExecutor::run(const EventSource& source, EventConsumer& consumer) const {
  ReorderBuffer buffer(options_);
  // Its image buffers circulate through the camera queue's slots (SensorQueue::push), so a
  // steady stream allocates nothing per event.
  SensorEvent incoming;
  RunSummary summary;
  bool more = true;
  while (more || !buffer.empty()) {
    if (more) {
      more = source(&incoming);
      if (more) {
        buffer.push(&incoming);
      } else {
        buffer.finish();
      }
    }
    for (const SensorEvent* event = buffer.ready(); event != nullptr; event = buffer.ready()) {
      if (!summary.first_stamp_ns) {
        summary.first_stamp_ns = event->stamp_ns;
      }
      summary.last_stamp_ns = event->stamp_ns;
      if (clock_ != nullptr) {
        clock_->set_now_ns(event->stamp_ns);
      }
      consumer.consume(*event);
      buffer.pop();
    }
  }
  summary.counts = buffer.counts();
  return summary;
}

}  // namespace avm::runtime
