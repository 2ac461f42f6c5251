// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Per-sensor event counts of a run, for the run summary. Counts only: they are identical for
// identical input whatever the thread count or the wall clock (DESIGN.md §5 "Determinism").
#ifndef AVM_FRAMEWORK_RUNTIME_RUN_COUNTS_H_
#define AVM_FRAMEWORK_RUNTIME_RUN_COUNTS_H_

#include <array>
#include <cstdint>
#include <string>

#include "framework/runtime/sensor_event.h"

namespace avm::runtime {

struct SensorCounts {
  int64_t read = 0;        // events the source gave
  int64_t dispatched = 0;  // events handed to the consumer
  // Dropped because the stamp did not increase within the sensor.
  int64_t dropped_not_increasing = 0;
  // Dropped because the event came later than the reorder window allows: older than what had
  // already been dispatched.
  int64_t dropped_late = 0;

  int64_t dropped() const { return dropped_not_increasing + dropped_late; }
  bool operator==(const SensorCounts& o) const {
    return read == o.read && dispatched == o.dispatched &&
           dropped_not_increasing == o.dropped_not_increasing && dropped_late == o.dropped_late;
  }
  bool operator!=(const SensorCounts& o) const { return !(*this == o); }
};

struct RunCounts {
  std::array<SensorCounts, kSensorCount> per_sensor{};

  SensorCounts& operator[](Sensor s) { return per_sensor[sensor_index(s)]; }
  const SensorCounts& operator[](Sensor s) const { return per_sensor[sensor_index(s)]; }
  bool operator==(const RunCounts& o) const { return per_sensor == o.per_sensor; }
  bool operator!=(const RunCounts& o) const { return !(*this == o); }

  // One line, the sensors that gave any event in the fixed order, e.g.
  // "imu: 2001 dispatched, 2 dropped (2 not increasing, 0 late); cameras: 101 dispatched";
  // "no events" when none did.
  std::string summary() const;
};

}  // namespace avm::runtime

#endif  // AVM_FRAMEWORK_RUNTIME_RUN_COUNTS_H_
