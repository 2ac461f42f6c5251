// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/run_counts.h"

namespace avm::runtime {

std::string RunCounts::summary() const {
  std::string out;
  for (const Sensor sensor : kSensorOrder) {
    const SensorCounts& c = (*this)[sensor];
    if (c.read == 0) {
      continue;
    }
    out += (out.empty() ? "" : "; ") + std::string(sensor_name(sensor)) + ": " +
           std::to_string(c.dispatched) + " dispatched";
    if (c.dropped() > 0) {
      out += ", " + std::to_string(c.dropped()) + " dropped (" +
             std::to_string(c.dropped_not_increasing) + " not increasing, " +
             std::to_string(c.dropped_late) + " late)";
    }
  }
  return out.empty() ? "no events" : out;
}

}  // namespace avm::runtime
