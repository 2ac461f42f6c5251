// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/sensor_queue.h"

#include <algorithm>
#include <cassert>

namespace avm::runtime {

void SensorQueue::push(SensorEvent* event) {
  assert(event->sensor == sensor_);
  assert(accepts(event->stamp_ns));
  if (size_ == slots_.size()) {
    // Full: unwrap the ring so that the new slots append after the newest event.
    std::rotate(slots_.begin(), slots_.begin() + static_cast<std::ptrdiff_t>(head_), slots_.end());
    head_ = 0;
    slots_.resize(std::max<size_t>(8, 2 * slots_.size()));
  }
  last_stamp_ = event->stamp_ns;
  SensorEvent& slot = slots_[(head_ + size_) % slots_.size()];
  slot.sensor = event->sensor;
  slot.stamp_ns = event->stamp_ns;
  slot.imu = event->imu;
  slot.wheels = event->wheels;
  slot.ground_truth = event->ground_truth;
  // Only image queues' slots hold images; another queue's would strand the buffers there.
  if (carries_images(sensor_)) {
    slot.images.swap(event->images);
  }
  ++size_;
}

void SensorQueue::pop() {
  assert(size_ > 0);
  head_ = (head_ + 1) % slots_.size();
  --size_;
}

}  // namespace avm::runtime
