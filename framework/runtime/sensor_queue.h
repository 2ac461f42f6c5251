// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// SensorQueue: the time-ordered FIFO of one sensor's events (DESIGN.md §1 "sensor queues").
//
// Contract: stamps strictly increase from push to push; the caller checks accepts() first
// (ReorderBuffer drops and reports what it refuses). Slots are reused as a ring. push() copies
// an event's plain fields into a free slot and, for camera sets, swaps the image vectors, so
// the caller gets that slot's old image buffers back: image buffers circulate only between the
// caller's staging event and the camera queue's slots, and a steady stream allocates nothing
// once the ring and the buffers have grown to size.
//
// Thread-safety: none; one thread owns a queue.
#ifndef AVM_FRAMEWORK_RUNTIME_SENSOR_QUEUE_H_
#define AVM_FRAMEWORK_RUNTIME_SENSOR_QUEUE_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "framework/runtime/sensor_event.h"

namespace avm::runtime {

class SensorQueue {
 public:
  explicit SensorQueue(Sensor sensor) : sensor_(sensor) {}

  Sensor sensor() const { return sensor_; }
  // The stamp of the last accepted event [ns], queued or already popped; nullopt before one.
  std::optional<int64_t> last_stamp() const { return last_stamp_; }
  // Whether an event at `stamp_ns` keeps the stamps strictly increasing.
  bool accepts(int64_t stamp_ns) const { return !last_stamp_ || stamp_ns > *last_stamp_; }

  // Appends *event. For a camera set, *event receives the image buffers of a recycled slot
  // (contents unspecified); other events keep theirs. Requires event->sensor == sensor() and
  // accepts(event->stamp_ns).
  void push(SensorEvent* event);

  bool empty() const { return size_ == 0; }
  size_t size() const { return size_; }
  // The oldest queued event; requires !empty(). Valid until the next pop() or push().
  const SensorEvent& front() const { return slots_[head_]; }
  void pop();

 private:
  Sensor sensor_;
  std::vector<SensorEvent> slots_;  // ring: size_ events from head_, wrapping
  size_t head_ = 0;
  size_t size_ = 0;
  std::optional<int64_t> last_stamp_;
};

}  // namespace avm::runtime

#endif  // AVM_FRAMEWORK_RUNTIME_SENSOR_QUEUE_H_
