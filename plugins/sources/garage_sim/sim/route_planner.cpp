// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/route_planner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plugins/sources/garage_sim/sim/drive_trajectory.h"
#include "plugins/sources/garage_sim/sim/path_geometry.h"

namespace avm::sim {
namespace {

void require(std::vector<std::string>& errors, bool ok, const std::string& message) {
  if (!ok) {
    errors.push_back(message);
  }
}

// Speed cap along a path: cruise per segment (split at corner middles), lateral limit.
std::vector<double> speed_cap(const SmoothPath& path, const std::vector<double>& cruise,
                              double lateral_accel) {
  const size_t n = static_cast<size_t>(std::lround(path.length / path.ds)) + 1;
  std::vector<double> cap(n);
  size_t seg = 0;
  for (size_t i = 0; i < n; ++i) {
    const double s = std::min(path.length, static_cast<double>(i) * path.ds);
    while (seg + 1 < cruise.size() && path.waypoint_mid_s[seg + 1] <= s) {
      ++seg;
    }
    const double kappa = std::abs(path_at(path, s).kappa);
    cap[i] = std::min(cruise[seg], kappa > 1e-9 ? std::sqrt(lateral_accel / kappa) : 1e9);
  }
  return cap;
}

}  // namespace

std::vector<std::string> validate_drive_params(const DriveParams& p) {
  std::vector<std::string> e;
  require(e, p.target_length_m >= 20.0, "target_length_m: must be ≥ 20");
  require(e, p.min_speed_mps > 0.0, "min_speed_mps: must be > 0");
  require(e, p.max_speed_mps >= p.min_speed_mps, "max_speed_mps: must be ≥ min_speed_mps");
  require(e, p.cruise_speed_min_mps >= p.min_speed_mps,
          "cruise_speed_min_mps: must be ≥ min_speed_mps");
  require(e, p.cruise_speed_max_mps <= p.max_speed_mps,
          "cruise_speed_max_mps: must be ≤ max_speed_mps");
  require(e, p.cruise_speed_max_mps >= p.cruise_speed_min_mps,
          "cruise_speed_max_mps: must be ≥ cruise_speed_min_mps");
  require(e, p.max_accel_mps2 > 0.0 && p.max_accel_mps2 <= 5.0,
          "max_accel_mps2: must be in (0, 5]");
  require(e, p.max_decel_mps2 > 0.0 && p.max_decel_mps2 <= 8.0,
          "max_decel_mps2: must be in (0, 8]");
  require(e, p.max_lateral_accel_mps2 > 0.0 && p.max_lateral_accel_mps2 <= 6.0,
          "max_lateral_accel_mps2: must be in (0, 6]");
  require(e, p.min_turn_radius_m >= 2.0, "min_turn_radius_m: must be ≥ 2");
  require(e, p.turn_radius_m >= p.min_turn_radius_m, "turn_radius_m: must be ≥ min_turn_radius_m");
  require(e, p.clothoid_length_m > 0.0 && p.clothoid_length_m <= 10.0,
          "clothoid_length_m: must be in (0, 10]");
  require(e, p.wheelbase_m > 0.5 && p.wheelbase_m < 6.0, "wheelbase_m: must be in (0.5, 6)");
  require(e, p.stand_still_s >= 3.0, "stand_still_s: must be ≥ 3");
  require(e, p.end_stand_still_s >= 0.0, "end_stand_still_s: must be ≥ 0");
  require(e, p.stops >= 0 && p.stops <= 50, "stops: must be in [0, 50]");
  require(e, p.stop_duration_s > 0.0, "stop_duration_s: must be > 0");
  require(e, p.park_speed_mps >= p.min_speed_mps && p.park_speed_mps <= p.max_speed_mps,
          "park_speed_mps: must be in [min_speed_mps, max_speed_mps]");
  require(e, p.rear_overhang_m >= 0.0, "rear_overhang_m: must be ≥ 0");
  require(e, p.park_rear_clearance_m >= 0.0, "park_rear_clearance_m: must be ≥ 0");
  require(e, p.revisits >= 0 && p.revisits <= 50, "revisits: must be in [0, 50]");
  require(e, p.revisit_detour_m >= 50.0, "revisit_detour_m: must be ≥ 50");
  require(e, p.pitch_per_accel_deg >= 0.0, "pitch_per_accel_deg: must be ≥ 0");
  require(e, p.roll_per_lateral_accel_deg >= 0.0, "roll_per_lateral_accel_deg: must be ≥ 0");
  require(e, p.suspension_frequency_hz > 0.2 && p.suspension_frequency_hz < 20.0,
          "suspension_frequency_hz: must be in (0.2, 20)");
  require(e, p.suspension_damping > 0.05 && p.suspension_damping <= 2.0,
          "suspension_damping: must be in (0.05, 2]");
  require(e, p.speed_smoothing_s >= 0.05 && p.speed_smoothing_s <= 2.0,
          "speed_smoothing_s: must be in [0.05, 2]");
  return e;
}

ReversePark plan_reverse_park(const Slot& slot, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                              const DriveParams& p) {
  return plan_reverse_park(slot, a, b, p, [&p](double turn) {
    return corner_shape(turn, p.min_turn_radius_m, p.clothoid_length_m).tangent_length;
  });
}

ReversePark plan_reverse_park(const Slot& slot, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                              const DriveParams& p,
                              const std::function<double(double)>& tangent_of) {
  ReversePark r;
  const Eigen::Vector2d d = (b - a).normalized();
  const Eigen::Vector2d entry = 0.5 * (slot.corners[0] + slot.corners[1]);
  const Eigen::Vector2d back = 0.5 * (slot.corners[2] + slot.corners[3]);
  const double depth = (back - entry).norm();
  const Eigen::Vector2d axis = (back - entry) / depth;
  const double det = -d.x() * axis.y() + axis.x() * d.y();
  if (std::abs(det) < 0.3) {
    r.why = "slot axis parallel to the approach";
    return r;
  }
  // a + t·d = entry + u·axis
  const Eigen::Vector2d rhs = entry - a;
  const double t = (-rhs.x() * axis.y() + axis.x() * rhs.y()) / det;
  const double u = (d.x() * rhs.y() - d.y() * rhs.x()) / det;
  if (u > 0.0) {
    r.why = "slot entry faces away from the approach line";
    return r;
  }
  const double turn =
      std::remainder(std::atan2(axis.y(), axis.x()) - std::atan2(-d.y(), -d.x()), 2.0 * M_PI);
  if (std::abs(turn) > 100.0 * M_PI / 180.0) {
    r.why = "slot angled against the approach direction";
    return r;
  }
  const double tangent = tangent_of(turn);
  const double inside = depth - p.rear_overhang_m - p.park_rear_clearance_m;
  if (-u + inside < tangent + 0.3) {
    r.why = "aisle and slot too short for the reverse turn";
    return r;
  }
  r.vertex = a + t * d;
  r.park = entry + inside * axis;
  r.along = t + tangent + 1.0;
  r.stop = a + r.along * d;
  r.ok = true;
  return r;
}

std::unique_ptr<Trajectory> plan_route(const World& world, const RouteSpec& route,
                                       const DriveParams& p) {
  const std::vector<std::string> problems = validate_drive_params(p);
  if (!problems.empty()) {
    throw std::runtime_error("drive: " + problems.front());
  }
  std::vector<Eigen::Vector2d> w = route.waypoints;
  if (w.size() < 2 || route.cruise_mps.size() + 1 != w.size()) {
    throw std::runtime_error("route: need ≥ 2 waypoints and one cruise speed per segment");
  }
  ReversePark park;
  if (route.park_slot >= 0) {
    if (route.park_slot >= static_cast<int>(world.slots.size())) {
      throw std::runtime_error("route: reverse_park slot " + std::to_string(route.park_slot) +
                               " is not in the world");
    }
    park = plan_reverse_park(world.slots[route.park_slot], w[w.size() - 2], w.back(), p);
    if (!park.ok) {
      throw std::runtime_error("route: reverse_park into slot " + std::to_string(route.park_slot) +
                               ": " + park.why);
    }
    w.back() = park.stop;
  }
  const double lat = 0.85 * p.max_lateral_accel_mps2;
  DriveLeg fwd;
  try {
    fwd.path = smooth_polyline(w, p.turn_radius_m, p.clothoid_length_m);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
  fwd.v_cap = speed_cap(fwd.path, route.cruise_mps, lat);
  for (const auto& [index, duration] : route.stops) {
    fwd.stops.emplace_back(fwd.path.waypoint_s.at(index), duration);
  }
  std::sort(fwd.stops.begin(), fwd.stops.end());
  for (const auto& [first, last] : route.revisits) {
    fwd.revisit_s.emplace_back(fwd.path.waypoint_mid_s.at(first), fwd.path.waypoint_mid_s.at(last));
  }
  std::vector<DriveLeg> legs;
  fwd.hold_after_s = park.ok ? 1.0 : p.end_stand_still_s;
  legs.push_back(std::move(fwd));
  if (park.ok) {
    DriveLeg rev;
    rev.direction = -1;
    rev.kind = "reverse_park";
    rev.path = smooth_polyline({park.stop, park.vertex, park.park}, p.min_turn_radius_m,
                               p.clothoid_length_m);
    rev.v_cap = speed_cap(rev.path, {p.park_speed_mps, p.park_speed_mps}, lat);
    rev.hold_after_s = p.end_stand_still_s;
    legs.push_back(std::move(rev));
  }
  DriveDynamics dyn;
  dyn.limits.max_accel_mps2 = p.max_accel_mps2;
  dyn.limits.max_decel_mps2 = p.max_decel_mps2;
  dyn.limits.smoothing_s = p.speed_smoothing_s;
  dyn.stand_still_s = route.stand_still_s;
  dyn.wheelbase_m = p.wheelbase_m;
  dyn.pitch_gain = p.pitch_per_accel_deg * M_PI / 180.0;
  dyn.roll_gain = p.roll_per_lateral_accel_deg * M_PI / 180.0;
  dyn.suspension_frequency_hz = p.suspension_frequency_hz;
  dyn.suspension_damping = p.suspension_damping;
  return build_drive(legs, dyn);
}

std::unique_ptr<Trajectory> plan_drive(const World& world, const DriveParams& params,
                                       uint64_t seed) {
  return plan_route(world, generate_route(world, params, seed), params);
}

std::unique_ptr<Trajectory> plan_drive_from_yaml(const World& world, const std::string& yaml_path,
                                                 const DriveParams& params) {
  return plan_route(world, read_route_yaml(world, yaml_path, params), params);
}

}  // namespace avm::sim
