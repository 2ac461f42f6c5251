// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// ReorderBuffer: turns the roughly interleaved stream of a source into one stream in global
// dispatch order (earlier stamp first, equal stamps in the fixed sensor order of
// sensor_event.h), through one SensorQueue per sensor and a reorder window in DATA time.
//
// Rules, all in data time, so the outcome depends only on the input sequence:
//   - An event is ready once the newest stamp read so far exceeds its stamp by more than
//     `reorder_window_ns`, or once the stream has finished.
//   - A sample whose stamp is not after the previous accepted stamp of its sensor is dropped.
//   - A sample that would go before what has already been dispatched (it came later than the
//     window allows) is dropped. A sample arriving within the window of the newest stamp read
//     is never dropped for this.
//   Each drop logs one warning line naming the sensor and both stamps, e.g.
//     imu: dropped sample at 1.000000000 s: not after the previous 1.005000000 s
//   and is counted; with `strict_stamps` it throws StampOrderError with the same text instead.
//
// Thread-safety: none; one thread owns a buffer.
#ifndef AVM_FRAMEWORK_RUNTIME_REORDER_BUFFER_H_
#define AVM_FRAMEWORK_RUNTIME_REORDER_BUFFER_H_

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/runtime/run_counts.h"
#include "framework/runtime/sensor_event.h"
#include "framework/runtime/sensor_queue.h"

namespace avm::runtime {

struct ReorderOptions {
  // How far [ns] of data time an event may arrive behind the newest one read and still be
  // put in order; also how long an event waits for later-arriving earlier ones. 0 releases an
  // event as soon as anything newer is read.
  int64_t reorder_window_ns = 100'000'000;
  // Throw StampOrderError instead of dropping an out-of-order sample.
  bool strict_stamps = false;
};

// Every problem with `options` ("reorder_window_ns: must be >= 0, got -1"); empty when valid.
std::vector<std::string> validate(const ReorderOptions& options);

// A sample out of order under strict_stamps; what() is the text the drop would have logged.
class StampOrderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ReorderBuffer {
 public:
  // Throws std::invalid_argument listing every problem of invalid options.
  explicit ReorderBuffer(const ReorderOptions& options = {});

  // Takes *event into its sensor's queue (SensorQueue::push: a camera set's image buffers are
  // swapped for recycled ones), or drops it as described above and leaves *event as is.
  // Returns whether it was taken. Throws StampOrderError for a drop under strict_stamps.
  bool push(SensorEvent* event);
  // The stream has ended: every queued event is ready.
  void finish() { finished_ = true; }

  // The next event in dispatch order if it is ready, else null. Valid until pop() or push().
  const SensorEvent* ready() const;
  // Removes ready() (which must be non-null) and counts it dispatched.
  void pop();
  bool empty() const;

  const RunCounts& counts() const { return counts_; }
  const ReorderOptions& options() const { return options_; }

 private:
  const SensorQueue* earliest() const;
  void drop(const SensorEvent& event, const std::string& why, int64_t* counter);

  ReorderOptions options_;
  std::array<SensorQueue, kSensorCount> queues_;
  std::optional<int64_t> newest_stamp_ns_;
  std::optional<int64_t> last_dispatched_stamp_ns_;
  Sensor last_dispatched_sensor_ = Sensor::kImu;
  bool finished_ = false;
  RunCounts counts_;
};

}  // namespace avm::runtime

#endif  // AVM_FRAMEWORK_RUNTIME_REORDER_BUFFER_H_
