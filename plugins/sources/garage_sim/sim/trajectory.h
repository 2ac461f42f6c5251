// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The ego vehicle's true motion: a car-like drive through the garage, as a function of time.
// Made by plan_drive (route_planner.cpp) from a route (YAML waypoints and manoeuvres, or one
// generated from the seed over the world's road graph) and the vehicle's kinematic limits.
//
// Frames (DESIGN.md §5): T_world_base maps base_link into world; base_link is at the rear-axle
// centre on the floor, x forward. Body pitch and roll (suspension response to acceleration,
// braking and turning) rotate the body about base_link; z stays 0. Time in int64 ns from the
// drive's start (t = 0 is the first sample; the drive starts standing still).
//
// Thread-safety: a Trajectory is immutable once planned; state_at() may be called from any
// thread.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_TRAJECTORY_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_TRAJECTORY_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace avm::sim {

struct VehicleState {
  int64_t stamp_ns = 0;
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  double x = 0.0, y = 0.0, yaw = 0.0;  // [m], [rad] the planar pose
  double pitch = 0.0, roll = 0.0;  // [rad] R = Rz(yaw)·Ry(pitch)·Rx(roll): braking → pitch > 0
  double speed = 0.0;              // [m/s] signed along base_link x (< 0 reversing)
  double yaw_rate = 0.0;           // [rad/s]
  double steering = 0.0;           // [rad] virtual front-axle-centre steering angle
  // Derivatives for the IMU, in base_link:
  Eigen::Vector3d angular_velocity_base = Eigen::Vector3d::Zero();      // [rad/s]
  Eigen::Vector3d angular_acceleration_base = Eigen::Vector3d::Zero();  // [rad/s²]
  Eigen::Vector3d linear_acceleration_base = Eigen::Vector3d::Zero();   // [m/s²] of base_link
};

// A named segment of the drive, for docs and the route summary (e.g. "reverse_park").
struct Manoeuvre {
  std::string kind;  // "stand", "drive", "stop", "turn", "reverse_park", "revisit"
  int64_t start_ns = 0;
  int64_t end_ns = 0;
};

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual int64_t start_ns() const = 0;  // 0
  virtual int64_t end_ns() const = 0;
  // The state at t, clamped to [start_ns, end_ns]; smooth (C² position) between samples.
  virtual VehicleState state_at(int64_t stamp_ns) const = 0;
  virtual double path_length_m() const = 0;  // travelled distance, forward and reverse
  virtual const std::vector<Manoeuvre>& manoeuvres() const = 0;
};

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_TRAJECTORY_H_
