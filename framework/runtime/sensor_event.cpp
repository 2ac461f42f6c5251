// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/sensor_event.h"

#include <array>
#include <cstdio>

#include "avm/sdk/status.h"
#include "framework/io/tum_trajectory.h"

namespace avm::runtime {
namespace {

void check_payload_stamp(Sensor sensor, int64_t payload_stamp_ns, int64_t event_stamp_ns) {
  if (payload_stamp_ns == event_stamp_ns) {
    return;
  }
  throw sdk::invalid_argument(std::string("source event: ") + sensor_name(sensor) +
                              " sample stamp " + format_stamp(payload_stamp_ns) +
                              " s differs from the event stamp " + format_stamp(event_stamp_ns) +
                              " s");
}

[[noreturn]] void missing_payload(Sensor sensor) {
  throw sdk::invalid_argument(std::string("source event: ") + sensor_name(sensor) +
                              " event without its payload");
}

// The pixel format each truth image must have (AVM_TRUTH_* order).
constexpr std::array<uint32_t, 3> kTruthFormats = {AVM_PIXEL_LABEL8, AVM_PIXEL_BGR8,
                                                   AVM_PIXEL_GRAY8};
constexpr std::array<const char*, 3> kTruthNames = {"labels", "flare-free BEV", "flare mask"};

void copy_images(Sensor sensor, const avm_source_event& view, SensorEvent* event) {
  if (view.images == nullptr || view.image_count == 0) {
    missing_payload(sensor);
  }
  const size_t expected = sensor == Sensor::kBev ? 1 : sensor == Sensor::kTruthImages ? 3 : 0;
  if (expected != 0 && view.image_count != expected) {
    throw sdk::invalid_argument(std::string("source event: ") + sensor_name(sensor) + " with " +
                                std::to_string(view.image_count) + " images; expected " +
                                std::to_string(expected));
  }
  event->images.resize(view.image_count);
  for (size_t i = 0; i < view.image_count; ++i) {
    const char* what = sensor == Sensor::kCameras ? "camera" : sensor_name(sensor);
    try {
      sdk::check_image_view(view.images[i], "image");  // short: no allocation per call
    } catch (const sdk::Error& e) {
      throw sdk::invalid_argument(std::string("source event: ") + what + " " +
                                  std::to_string(i) + " " + e.what());
    }
    if (sensor == Sensor::kBev && view.images[i].format != AVM_PIXEL_BGR8) {
      throw sdk::invalid_argument("source event: bev image is not BGR8");
    }
    if (sensor == Sensor::kTruthImages && view.images[i].format != kTruthFormats[i]) {
      throw sdk::invalid_argument(std::string("source event: truth image ") + kTruthNames[i] +
                                  " has the wrong pixel format");
    }
    event->images[i].assign(view.images[i]);
  }
}

}  // namespace

const char* sensor_name(Sensor sensor) {
  switch (sensor) {
    case Sensor::kImu:
      return "imu";
    case Sensor::kWheels:
      return "wheels";
    case Sensor::kCameras:
      return "cameras";
    case Sensor::kBev:
      return "bev";
    case Sensor::kGroundTruth:
      return "ground_truth";
    case Sensor::kTruthImages:
      return "truth_images";
  }
  return "unknown";
}

avm_sensor_kind sensor_kind(Sensor sensor) {
  switch (sensor) {
    case Sensor::kImu:
      return AVM_SENSOR_IMU;
    case Sensor::kWheels:
      return AVM_SENSOR_WHEELS;
    case Sensor::kCameras:
      return AVM_SENSOR_CAMERAS;
    case Sensor::kBev:
      return AVM_SENSOR_BEV;
    case Sensor::kGroundTruth:
      return AVM_SENSOR_GROUND_TRUTH;
    case Sensor::kTruthImages:
      return AVM_SENSOR_TRUTH_IMAGES;
  }
  return AVM_SENSOR_GROUND_TRUTH;
}

std::optional<Sensor> sensor_from_kind(uint32_t kind) {
  for (const Sensor sensor : kSensorOrder) {
    if (kind == static_cast<uint32_t>(sensor_kind(sensor))) {
      return sensor;
    }
  }
  return std::nullopt;
}

std::string sensor_mask_names(uint32_t mask) {
  std::string names;
  uint32_t known = 0;
  for (const Sensor sensor : kSensorOrder) {
    const auto bit = static_cast<uint32_t>(sensor_kind(sensor));
    known |= bit;
    if ((mask & bit) != 0) {
      names += (names.empty() ? "" : ", ") + std::string(sensor_name(sensor));
    }
  }
  if ((mask & ~known) != 0) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%x", mask & ~known);
    names += (names.empty() ? "" : ", ") + std::string(hex);
  }
  return names.empty() ? "none" : names;
}

std::string format_stamp(int64_t stamp_ns) { return io::format_tum_stamp(stamp_ns); }

void copy_event(const avm_source_event& view, SensorEvent* event) {
  const std::optional<Sensor> sensor = sensor_from_kind(static_cast<uint32_t>(view.kind));
  if (!sensor) {
    throw sdk::invalid_argument("source event: kind " + sensor_mask_names(view.kind) +
                                " is not exactly one sensor");
  }
  event->sensor = *sensor;
  event->stamp_ns = view.stamp_ns;
  switch (*sensor) {
    case Sensor::kImu:
      if (view.imu == nullptr) {
        missing_payload(*sensor);
      }
      check_payload_stamp(*sensor, view.imu->stamp_ns, view.stamp_ns);
      event->imu = *view.imu;
      break;
    case Sensor::kWheels:
      if (view.wheels == nullptr) {
        missing_payload(*sensor);
      }
      check_payload_stamp(*sensor, view.wheels->stamp_ns, view.stamp_ns);
      event->wheels = *view.wheels;
      break;
    case Sensor::kGroundTruth:
      if (view.ground_truth == nullptr) {
        missing_payload(*sensor);
      }
      check_payload_stamp(*sensor, view.ground_truth->stamp_ns, view.stamp_ns);
      event->ground_truth = *view.ground_truth;
      break;
    case Sensor::kCameras:
    case Sensor::kBev:
    case Sensor::kTruthImages:
      copy_images(*sensor, view, event);
      break;
  }
}

}  // namespace avm::runtime
