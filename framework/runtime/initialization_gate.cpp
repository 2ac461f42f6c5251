// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/initialization_gate.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <utility>

#include "avm/sdk/params.h"

namespace avm::runtime {
namespace {

constexpr uint32_t kInputSensors = AVM_SENSOR_CAMERAS | AVM_SENSOR_IMU | AVM_SENSOR_WHEELS;

// "5.0", "2.5", "0.25": the shortest exact form, with at least one decimal.
std::string seconds_text(double seconds) {
  std::string text = sdk::ParamValue::format_double(seconds);
  if (text.find_first_of(".e") == std::string::npos) {
    text += ".0";
  }
  return text;
}

InitializationOptions checked(const InitializationOptions& options) {
  const std::vector<std::string> problems = validate(options);
  if (problems.empty()) {
    return options;
  }
  std::string message = "invalid initialization options";
  for (const auto& p : problems) {
    message += "; " + p;
  }
  throw std::invalid_argument(message);
}

uint32_t checked_mask(const std::string& fusion_mode, uint32_t required) {
  if ((required & ~kInputSensors) == 0) {
    return required;
  }
  throw std::invalid_argument("fusion mode '" + fusion_mode + "' requires " +
                              sensor_mask_names(required & ~kInputSensors) +
                              ", which is not a pipeline input (cameras, imu, wheels)");
}

}  // namespace

std::vector<std::string> validate(const InitializationOptions& options) {
  std::vector<std::string> problems;
  if (!(options.timeout_s > 0.0 && options.timeout_s <= 3600.0)) {
    problems.push_back("init.timeout_s: must be in (0, 3600], got " +
                       sdk::ParamValue::format_double(options.timeout_s));
  }
  return problems;
}

InitializationGate::InitializationGate(std::string fusion_mode, uint32_t required_sensors,
                                       const InitializationOptions& options)
    : fusion_mode_(std::move(fusion_mode)),
      required_(checked_mask(fusion_mode_, required_sensors)),
      timeout_ns_(std::llround(checked(options).timeout_s * 1e9)),
      timeout_text_(seconds_text(options.timeout_s)) {}

bool InitializationGate::observe(const SensorEvent& event) {
  if (initialized() || event.sensor == Sensor::kGroundTruth ||
      event.sensor == Sensor::kTruthImages) {
    return initialized();
  }
  // A BEV frame stands in for the camera images it was stitched from.
  seen_ |= event.sensor == Sensor::kBev ? static_cast<uint32_t>(AVM_SENSOR_CAMERAS)
                                        : static_cast<uint32_t>(sensor_kind(event.sensor));
  last_stamp_ns_ = event.stamp_ns;
  if ((event.sensor == Sensor::kCameras || event.sensor == Sensor::kBev) && !first_image_ns_) {
    first_image_ns_ = event.stamp_ns;
  }

  if (missing_sensors() == 0) {
    initialized_at_ns_ = event.stamp_ns;
    spdlog::info("initialization: fusion mode '{}' initialized at t={} s (needs {})", fusion_mode_,
                 format_stamp(event.stamp_ns), sensor_mask_names(required_));
    return true;
  }
  if (logged_missing_ != missing_sensors()) {
    logged_missing_ = missing_sensors();
    spdlog::info("initialization: fusion mode '{}' waits for {}", fusion_mode_,
                 sensor_mask_names(missing_sensors()));
  }
  if (first_image_ns_ && event.stamp_ns - *first_image_ns_ >= timeout_ns_) {
    throw InitializationError(
        failure_prefix() + " by t=" + format_stamp(event.stamp_ns) + " s (" + timeout_text_ +
        " s of data time after the first image at t=" + format_stamp(*first_image_ns_) + " s)");
  }
  return false;
}

void InitializationGate::finish() const {
  if (initialized()) {
    return;
  }
  if (!last_stamp_ns_) {
    throw InitializationError(failure_prefix() + ": the source gave no data");
  }
  throw InitializationError(failure_prefix() +
                            " by the end of the data at t=" + format_stamp(*last_stamp_ns_) + " s");
}

std::string InitializationGate::failure_prefix() const {
  return "initialization failed: fusion mode '" + fusion_mode_ + "' needs " +
         sensor_mask_names(required_) + "; no data from " + sensor_mask_names(missing_sensors());
}

}  // namespace avm::runtime
