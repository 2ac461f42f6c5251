// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// SensorEvent: one sensor event owned by the kernel, a deep copy of what a source's next()
// returned (abi.h avm_source_event, whose views are valid only until the next call).
//
// The fixed sensor order, which breaks ties between equal stamps, is
//     imu, wheels, cameras, bev, ground_truth, truth_images.
// Motion samples come before the image set of the same stamp so that, when the front-end asks
// the fusion mode for the pose at an image's stamp, every IMU and wheel sample up to and
// including that stamp has already been added: the prediction interpolates instead of
// extrapolating, and it does not depend on how the source happened to interleave the sensors.
// IMU precedes wheels for the same reason one level down (a fusion mode that integrates the
// gyro between wheel samples sees the rate at t before the wheel sample at t). A BEV frame (an
// AVM unit's output, in place of the camera images) is an image frame like a camera set. Ground
// truth comes last: nothing in the pipeline reads it, so it only annotates what was dispatched
// before it.
#ifndef AVM_FRAMEWORK_RUNTIME_SENSOR_EVENT_H_
#define AVM_FRAMEWORK_RUNTIME_SENSOR_EVENT_H_

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "avm/sdk/image.h"

namespace avm::runtime {

// The sensors, enumerated in the fixed dispatch order for equal stamps (see above).
enum class Sensor : int {
  kImu = 0,
  kWheels = 1,
  kCameras = 2,
  kBev = 3,
  kGroundTruth = 4,
  kTruthImages = 5
};

inline constexpr int kSensorCount = 6;
inline constexpr std::array<Sensor, kSensorCount> kSensorOrder = {
    Sensor::kImu, Sensor::kWheels,      Sensor::kCameras,
    Sensor::kBev, Sensor::kGroundTruth, Sensor::kTruthImages};

// Position in the fixed order, 0 first; also the index into per-sensor arrays.
inline int sensor_index(Sensor sensor) { return static_cast<int>(sensor); }

// "imu", "wheels", "cameras", "bev", "ground_truth", "truth_images": how messages, logs and
// summaries name a sensor.
const char* sensor_name(Sensor sensor);

// The avm_sensor_kind bit of a sensor, and back (nullopt unless exactly one known bit is set).
avm_sensor_kind sensor_kind(Sensor sensor);
std::optional<Sensor> sensor_from_kind(uint32_t kind);

// The sensors of an avm_sensor_kind mask, in the fixed order: "imu, wheels"; "none" for 0.
// Unknown bits are written as hex ("0x10").
std::string sensor_mask_names(uint32_t mask);

// A stamp [ns] as "<seconds>.<9 digits>", by integer arithmetic (DESIGN.md §5).
std::string format_stamp(int64_t stamp_ns);

struct SensorEvent {
  Sensor sensor = Sensor::kImu;
  int64_t stamp_ns = 0;  // [ns]; equals the payload's own stamp for imu, wheels, ground truth
  // kCameras: one image per rig camera, rig order; each keeps the stamp of its view.
  // kBev: one BGR8 image. kTruthImages: labels, flare-free BEV, flare mask (AVM_TRUTH_*).
  std::vector<sdk::Image> images;
  avm_imu_sample imu{};             // kImu: in the imu frame
  avm_wheel_sample wheels{};        // kWheels
  avm_stamped_pose ground_truth{};  // kGroundTruth: T_world_base
};

// Whether the sensor's events carry images (cameras, bev, truth_images).
inline bool carries_images(Sensor sensor) {
  return sensor == Sensor::kCameras || sensor == Sensor::kBev || sensor == Sensor::kTruthImages;
}

// Whether `a` is dispatched before `b`: earlier stamp first, equal stamps in the fixed order.
inline bool dispatched_before(const SensorEvent& a, const SensorEvent& b) {
  if (a.stamp_ns != b.stamp_ns) {
    return a.stamp_ns < b.stamp_ns;
  }
  return sensor_index(a.sensor) < sensor_index(b.sensor);
}

// Deep-copies `view` into *event, reusing its image buffers (no allocation once they are large
// enough). Throws sdk::Error (invalid argument) naming the problem for a malformed event: not
// exactly one known kind, a missing payload, a malformed image, or a payload stamp that differs
// from the event's.
void copy_event(const avm_source_event& view, SensorEvent* event);

}  // namespace avm::runtime

#endif  // AVM_FRAMEWORK_RUNTIME_SENSOR_EVENT_H_
