// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/reorder_buffer.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cassert>

namespace avm::runtime {

std::vector<std::string> validate(const ReorderOptions& options) {
  std::vector<std::string> problems;
  if (options.reorder_window_ns < 0) {
    problems.push_back("reorder_window_ns: must be >= 0, got " +
                       std::to_string(options.reorder_window_ns));
  }
  return problems;
}

namespace {

ReorderOptions checked(const ReorderOptions& options) {
  const std::vector<std::string> problems = validate(options);
  if (problems.empty()) {
    return options;
  }
  std::string message = "invalid reorder options";
  for (const auto& p : problems) {
    message += "; " + p;
  }
  throw std::invalid_argument(message);
}

}  // namespace

ReorderBuffer::ReorderBuffer(const ReorderOptions& options)
    : options_(checked(options)),
      // Indexed by sensor_index(), i.e. in kSensorOrder.
      queues_{SensorQueue(Sensor::kImu),         SensorQueue(Sensor::kWheels),
              SensorQueue(Sensor::kCameras),     SensorQueue(Sensor::kBev),
              SensorQueue(Sensor::kGroundTruth), SensorQueue(Sensor::kTruthImages)} {}

bool ReorderBuffer::push(SensorEvent* event) {
  SensorCounts& counts = counts_[event->sensor];
  ++counts.read;
  SensorQueue& queue = queues_[sensor_index(event->sensor)];
  if (!queue.accepts(event->stamp_ns)) {
    drop(*event, "not after the previous " + format_stamp(*queue.last_stamp()) + " s",
         &counts.dropped_not_increasing);
    return false;
  }
  if (last_dispatched_stamp_ns_ &&
      (event->stamp_ns < *last_dispatched_stamp_ns_ ||
       (event->stamp_ns == *last_dispatched_stamp_ns_ &&
        sensor_index(event->sensor) < sensor_index(last_dispatched_sensor_)))) {
    drop(*event,
         std::string("arrived after ") + sensor_name(last_dispatched_sensor_) + " at " +
             format_stamp(*last_dispatched_stamp_ns_) + " s had been dispatched (reorder window " +
             format_stamp(options_.reorder_window_ns) + " s)",
         &counts.dropped_late);
    return false;
  }
  newest_stamp_ns_ = std::max(newest_stamp_ns_.value_or(event->stamp_ns), event->stamp_ns);
  queue.push(event);
  return true;
}

void ReorderBuffer::drop(const SensorEvent& event, const std::string& why, int64_t* counter) {
  const std::string message = std::string(sensor_name(event.sensor)) + ": dropped sample at " +
                              format_stamp(event.stamp_ns) + " s: " + why;
  if (options_.strict_stamps) {
    throw StampOrderError(message);
  }
  spdlog::warn("{}", message);
  ++*counter;
}

const SensorQueue* ReorderBuffer::earliest() const {
  const SensorQueue* best = nullptr;
  // In the fixed order, so that of equal stamps the first sensor wins.
  for (const SensorQueue& queue : queues_) {
    if (queue.empty()) {
      continue;
    }
    if (best == nullptr || queue.front().stamp_ns < best->front().stamp_ns) {
      best = &queue;
    }
  }
  return best;
}

const SensorEvent* ReorderBuffer::ready() const {
  const SensorQueue* queue = earliest();
  if (queue == nullptr) {
    return nullptr;
  }
  const SensorEvent& event = queue->front();
  if (finished_) {
    return &event;
  }
  // newest >= stamp for every queued event, so the unsigned difference is exact for any stamps.
  const uint64_t behind =
      static_cast<uint64_t>(*newest_stamp_ns_) - static_cast<uint64_t>(event.stamp_ns);
  return behind > static_cast<uint64_t>(options_.reorder_window_ns) ? &event : nullptr;
}

void ReorderBuffer::pop() {
  const SensorQueue* earliest_queue = earliest();
  assert(earliest_queue != nullptr);
  SensorQueue& queue = queues_[sensor_index(earliest_queue->sensor())];
  last_dispatched_stamp_ns_ = queue.front().stamp_ns;
  last_dispatched_sensor_ = queue.sensor();
  ++counts_[queue.sensor()].dispatched;
  queue.pop();
}

bool ReorderBuffer::empty() const { return earliest() == nullptr; }

}  // namespace avm::runtime
