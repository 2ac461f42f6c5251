// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The two ends of an executor: where events come from and where they go.
//
// EventSource fills *event with the next event and returns true, or returns false at the end
// of the data. It may reuse the buffers *event already holds (the executors hand it recycled
// ones). Its events need only be roughly interleaved across sensors (ReorderBuffer orders
// them). Errors are exceptions. Tests feed hand-made streams through a lambda; a source plugin
// comes in through sdk_event_source().
//
// EventConsumer receives every event that survives reordering, once, in dispatch order, on the
// executor's thread. The event is valid for the duration of the call only. An exception thrown
// by consume() (e.g. InitializationError) stops the run and propagates out of run().
#ifndef AVM_FRAMEWORK_RUNTIME_EVENT_SOURCE_H_
#define AVM_FRAMEWORK_RUNTIME_EVENT_SOURCE_H_

#include <functional>

#include "avm/sdk/source.h"
#include "framework/runtime/sensor_event.h"

namespace avm::runtime {

using EventSource = std::function<bool(SensorEvent* event)>;

class EventConsumer {
 public:
  virtual ~EventConsumer() = default;
  virtual void consume(const SensorEvent& event) = 0;
};

// Adapts a source plugin: each call pulls source.next() and deep-copies the event (copy_event),
// so nothing refers to the plugin's views after the call. The plugin instance must outlive the
// returned function. Throws sdk::Error for a failing next() or a malformed event.
EventSource sdk_event_source(const sdk::Source& source);

}  // namespace avm::runtime

#endif  // AVM_FRAMEWORK_RUNTIME_EVENT_SOURCE_H_
