// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The rig: a vehicle's sensors and their calibration, as plain data (DESIGN.md §4, §5).
// Filled by load_rig (rig_loader.h) from a rig.yaml; docs/rig.md documents every key.
//
// Frames (REP-103): base_link x forward, y left, z up, origin at the rear-axle centre on the
// floor. A camera's pose is that of its optical frame <name>_optical (z along the axis,
// x right, y down), which its camera-model plugin projects from. T_a_b maps frame b into a.
#ifndef AVM_FRAMEWORK_RIG_RIG_H_
#define AVM_FRAMEWORK_RIG_RIG_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "avm/sdk/params.h"
#include "framework/config/problem.h"
#include "framework/rig/bev_geometry.h"

namespace avm::rig {

inline constexpr int kRigVersion = 1;

struct Camera {
  std::string name;      // letters, digits, '_'; unique in the rig
  std::string model;     // camera_model plugin
  sdk::ParamSet params;  // the model's parameters, typed by its schema; width/height filled in
  int width = 0;         // [px]
  int height = 0;        // [px]
  Eigen::Isometry3d T_base_cam = Eigen::Isometry3d::Identity();  // base_link ← <name>_optical
  double time_offset_s = 0.0;  // added to the camera's stamps to give base time [s]
  config::Location location;   // where the camera is in the rig file

  std::string optical_frame() const { return name + "_optical"; }
};

struct Imu {
  Eigen::Isometry3d T_base_imu = Eigen::Isometry3d::Identity();  // base_link ← imu
  double time_offset_s = 0.0;                                    // [s]
};

// Wheel order everywhere: front left, front right, rear left, rear right.
struct Wheels {
  std::array<double, 4> radii_m{};  // [m]
  int64_t ticks_per_revolution = 0;
  double front_track_m = 0.0;  // distance between the front wheels' contact points [m]
  double rear_track_m = 0.0;   // [m]
  double wheelbase_m = 0.0;    // front to rear axle [m]
  double time_offset_s = 0.0;  // [s]
};

struct Rig {
  int rig_version = kRigVersion;
  std::string name;
  std::vector<Camera> cameras;
  BevGeometry bev;
  std::optional<Imu> imu;        // absent: the vehicle has no IMU
  std::optional<Wheels> wheels;  // absent: no wheel odometry
  // For tools whose vehicle frame is not REP-103: base_link ← their vehicle frame.
  std::optional<Eigen::Isometry3d> T_base_vehicle;

  const Camera* find_camera(const std::string& camera_name) const;
};

}  // namespace avm::rig

#endif  // AVM_FRAMEWORK_RIG_RIG_H_
