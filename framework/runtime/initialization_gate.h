// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// InitializationGate: pluggable-sensor initialization (DESIGN.md §1). The fusion mode declares
// the sensors it needs (avm_sensor_kind bits: cameras, imu, wheels); the gate is fed every
// dispatched event and reports initialized once each required sensor has given data. The
// front-end starts predicting poses from then on; motion samples go to the fusion mode before
// that too.
//
//   - While waiting it logs which sensors it still waits for, once per change (info level):
//       initialization: fusion mode 'imu_wheel' waits for wheels
//   - Once initialized it logs the stamp and stays initialized.
//   - If it is still waiting `timeout_s` of DATA time after the first image, it throws
//     InitializationError on the first event at or after that point, naming every missing
//     sensor, the fusion mode and the stamp reached:
//       initialization failed: fusion mode 'imu_wheel' needs imu, wheels; no data from wheels
//       by t=6.000000000 s (5.0 s of data time after the first image at t=1.000000000 s)
//   - finish() at the end of the data throws the same kind of message if it never initialized.
// Ground-truth events are ignored: the pipeline never reads ground truth (DESIGN.md §5).
//
// Deterministic: it looks only at event kinds and stamps. Thread-safety: none.
#ifndef AVM_FRAMEWORK_RUNTIME_INITIALIZATION_GATE_H_
#define AVM_FRAMEWORK_RUNTIME_INITIALIZATION_GATE_H_

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/runtime/sensor_event.h"

namespace avm::runtime {

struct InitializationOptions {
  // How long [s] of data time after the first image the gate waits for the required sensors.
  // In (0, 3600].
  double timeout_s = 5.0;
};

// Every problem with `options` ("init.timeout_s: must be in (0, 3600], got 0"); empty if valid.
std::vector<std::string> validate(const InitializationOptions& options);

class InitializationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InitializationGate {
 public:
  // `fusion_mode`: the plugin's name, for messages; `required_sensors`: its required_sensors()
  // mask. Throws std::invalid_argument for invalid options or a mask with bits other than
  // cameras, imu and wheels (ground truth is never an input).
  InitializationGate(std::string fusion_mode, uint32_t required_sensors,
                     const InitializationOptions& options = {});

  // Feeds one dispatched event, in dispatch order; returns initialized(). Throws
  // InitializationError when the timeout has passed without every required sensor.
  bool observe(const SensorEvent& event);
  // The data has ended; throws InitializationError if the gate never initialized.
  void finish() const;

  bool initialized() const { return initialized_at_ns_.has_value(); }
  // The stamp of the event with which the gate initialized.
  std::optional<int64_t> initialized_at_ns() const { return initialized_at_ns_; }
  uint32_t required_sensors() const { return required_; }
  // Required sensors without data so far (avm_sensor_kind bits).
  uint32_t missing_sensors() const { return required_ & ~seen_; }
  const std::string& fusion_mode() const { return fusion_mode_; }

 private:
  std::string failure_prefix() const;

  std::string fusion_mode_;
  uint32_t required_;
  int64_t timeout_ns_;
  std::string timeout_text_;  // "5.0", as the message writes it
  uint32_t seen_ = 0;
  std::optional<uint32_t> logged_missing_;
  std::optional<int64_t> first_image_ns_;
  std::optional<int64_t> last_stamp_ns_;
  std::optional<int64_t> initialized_at_ns_;
};

}  // namespace avm::runtime

#endif  // AVM_FRAMEWORK_RUNTIME_INITIALIZATION_GATE_H_
