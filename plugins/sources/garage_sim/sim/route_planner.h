// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The ego vehicle's drive: a route (waypoints in world [m] and manoeuvres) turned into a
// Trajectory with car-like kinematics (drive_trajectory.h).
//
// plan_drive() makes the default route from the seed over World::roads (route_generator.cpp):
// it starts standing still, explores the road graph without U-turns (preferring edges not yet
// driven and connector aisles, i.e. long bare-floor stretches), closes `revisits` loops, each
// the shortest back onto an aisle driven before whose two passes over the same place are
// ≥ revisit_detour_m of path and ≥ 63 s (RevisitParams::min_dt_s + 3 s) apart (a revisit, in
// either direction), adds `stops` full stops at intersections where it turns, and ends with
// a reverse park into a free slot chosen so that the path length (reverse leg included) comes
// within −4 %..0 % of target_length_m (longer only where the revisits need more: the default
// garage's shortest loop is ~240 m). Of 64 seeded attempts it keeps the quickest with every
// feature (the revisits, ≥ 4 turns, a bare-floor stretch ≥ 40 m where the graph has one).
// plan_drive_from_yaml() reads a route file (format below). Both throw std::runtime_error with
// the reason (file:line: key: problem for YAML) when the route cannot be driven.
//
// Route file (YAML):
//   route_version: 1          # required
//   stand_still_s: 4.0        # optional [s], default DriveParams.stand_still_s
//   cruise_speed_mps: 3.0     # optional [m/s], default the middle of the cruise range
//   steps:                    # required, in order
//     - [12.0, 10.0]          # a waypoint [x, y], world [m]; the first is the start
//     - [48.0, 10.0]
//     - {stop: 2.0}           # stand still 2 s at the previous waypoint (before its turn)
//     - {speed: 2.0}          # cruise speed [m/s] from the previous waypoint on
//     - [48.0, 30.0]
//     - {reverse_park: 17}    # last step: reverse into free slot 17 (World::slots id); the last
//                             # segment must run along the slot's aisle
// The route turns at each waypoint with turn_radius_m; every waypoint must lie in an aisle.
//
// Thread-safety: plain functions; the World is only read.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_ROUTE_PLANNER_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_ROUTE_PLANNER_H_

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "plugins/sources/garage_sim/sim/trajectory.h"
#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim {

struct DriveParams {
  double target_length_m = 300.0;       // [m] default route: its path length (−4 %..0 %)
  double cruise_speed_min_mps = 2.5;    // [m/s] per-segment cruise speed drawn in [min, max]
  double cruise_speed_max_mps = 3.5;    // [m/s]
  double min_speed_mps = 1.0;           // [m/s] no cruise (or park) speed below this
  double max_speed_mps = 4.0;           // [m/s] no cruise speed above this
  double max_accel_mps2 = 1.0;          // [m/s²]
  double max_decel_mps2 = 1.5;          // [m/s²] braking, positive
  double max_lateral_accel_mps2 = 2.0;  // [m/s²] in turns (planned at 85% for smoothing)
  double turn_radius_m = 5.5;           // [m] radius of the route's turns (≥ min_turn_radius_m)
  double min_turn_radius_m = 5.0;       // [m] the car's minimum radius (used by the reverse park)
  double clothoid_length_m = 2.0;       // [m] curvature ramp of each turn's entry and exit
  double wheelbase_m = 2.8;             // [m] from the rig, for the virtual steering angle
  double stand_still_s = 3.0;           // [s] standing still at the start (≥ 3)
  double end_stand_still_s = 2.0;       // [s] standing still at the end
  int stops = 2;                        // default route: full stops at intersections
  double stop_duration_s = 2.0;         // [s]
  bool reverse_park = true;             // default route: end with a reverse park
  double park_speed_mps = 1.2;          // [m/s] cruise speed of the park's approach and reverse
  double rear_overhang_m = 1.0;         // [m] base_link to the rear bumper
  double park_rear_clearance_m = 0.4;   // [m] rear bumper to the slot's back edge when parked
  int revisits = 1;                     // default route: revisits of earlier aisles
  double revisit_detour_m = 150.0;      // [m] least path between two passes of a revisit
  double pitch_per_accel_deg = 0.8;     // [deg/(m/s²)] nose down per m/s² of braking
  double roll_per_lateral_accel_deg = 0.6;  // [deg/(m/s²)] outward roll
  double suspension_frequency_hz = 1.5;     // [Hz] body's natural frequency
  double suspension_damping = 0.7;          // damping ratio
  double speed_smoothing_s = 0.4;           // [s] box-filter width of the speed profile
};

std::vector<std::string> validate_drive_params(const DriveParams& params);

// A route before planning: what plan_drive generates and a route file holds.
struct RouteSpec {
  std::vector<Eigen::Vector2d> waypoints;     // [m] world
  std::vector<double> cruise_mps;             // per segment (waypoints.size() − 1)
  std::vector<std::pair<int, double>> stops;  // (waypoint index, duration [s])
  std::vector<std::pair<int, int>> revisits;  // waypoint ranges [first, last] revisited
  int park_slot = -1;                         // World::slots index, −1: no park
  double stand_still_s = 3.0;                 // [s]
};

// The default route from the seed (RngStream::kRoute). Throws std::runtime_error if the road
// graph is empty or has no way on.
RouteSpec generate_route(const World& world, const DriveParams& params, uint64_t seed);

// Reads a route file; throws std::runtime_error "path:line:col: key: problem".
RouteSpec read_route_yaml(const World& world, const std::string& yaml_path,
                          const DriveParams& params);

std::unique_ptr<Trajectory> plan_route(const World& world, const RouteSpec& route,
                                       const DriveParams& params);
std::unique_ptr<Trajectory> plan_drive(const World& world, const DriveParams& params,
                                       uint64_t seed);
std::unique_ptr<Trajectory> plan_drive_from_yaml(const World& world, const std::string& yaml_path,
                                                 const DriveParams& params);

// Reverse park geometry for `slot` approached along the line a→b: the car stops at `stop`
// (on the line past the slot), reverses through a turn at `vertex` (where the line meets the
// slot's axis) and ends at `park` (base_link inside the slot, nose out). ok == false with
// `why` when the slot does not fit the manoeuvre from this direction.
struct ReversePark {
  bool ok = false;
  std::string why;
  Eigen::Vector2d stop = Eigen::Vector2d::Zero();
  Eigen::Vector2d vertex = Eigen::Vector2d::Zero();
  Eigen::Vector2d park = Eigen::Vector2d::Zero();
  double along = 0.0;  // [m] distance from a to `stop` along the line
};
ReversePark plan_reverse_park(const Slot& slot, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                              const DriveParams& params);
// The same with the reverse turn's tangent length [m] for a turn [rad] from `tangent_of`
// (min_turn_radius_m, clothoid_length_m), so that a caller trying many slots reuses corners.
ReversePark plan_reverse_park(const Slot& slot, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                              const DriveParams& params,
                              const std::function<double(double)>& tangent_of);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_ROUTE_PLANNER_H_
