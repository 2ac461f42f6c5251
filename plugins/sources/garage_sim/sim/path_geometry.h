// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Path geometry of the drive: a polyline of waypoints (world [m]) smoothed into straight lines
// joined by clothoid–arc–clothoid corners, so curvature, and with it the yaw rate, is
// continuous. The path is the integral of a piecewise-linear curvature profile κ(s) from the
// first waypoint along the first segment's direction; headings are exact, positions are
// integrated with ds steps (error O(ds²) per metre, ~1e-6 m over a kilometre at 1 cm).
//
// A corner of turn angle Δ with radius R and clothoid length Lc: if |Δ| ≥ Lc/R, a clothoid from
// κ = 0 to ±1/R over Lc, an arc of (|Δ| − Lc/R)·R, and a clothoid back; else two clothoids
// whose peak curvature |Δ|/Lc stays below 1/R. The corner is symmetric about the vertex's
// bisector and begins `tangent_length` before the vertex. Plain functions, no state.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_PATH_GEOMETRY_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_PATH_GEOMETRY_H_

#include <Eigen/Core>
#include <vector>

namespace avm::sim {

struct PathSample {
  double s = 0.0;      // [m] arc length from the path's start
  double x = 0.0;      // [m] world
  double y = 0.0;      // [m] world
  double theta = 0.0;  // [rad] direction of travel along the path, unwrapped
  double kappa = 0.0;  // [1/m] curvature, > 0 turning left (counter-clockwise)
};

struct CornerShape {
  double turn = 0.0;             // [rad] signed turn angle Δ
  double kappa_peak = 0.0;       // [1/m] signed peak curvature
  double clothoid_length = 0.0;  // [m] each of the two clothoids
  double arc_length = 0.0;       // [m] the constant-curvature middle
  double tangent_length = 0.0;   // [m] vertex to the corner's start (and to its end)
  double length() const { return 2.0 * clothoid_length + arc_length; }
};

// The corner for turn angle `turn` (|turn| < π − 0.05), radius ≥ radius_m.
CornerShape corner_shape(double turn, double radius_m, double clothoid_length_m);

struct SmoothPath {
  std::vector<PathSample> samples;  // spacing ds, first at s = 0, last at s = length
  double ds = 0.01;                 // [m]
  double length = 0.0;              // [m]
  // Per waypoint: the arc length where the car is "at" the waypoint: the start of its corner
  // (where a stop there stands), the path's ends for the first and last, the vertex itself
  // for straight-through waypoints.
  std::vector<double> waypoint_s;
  // Per waypoint: the middle of its corner (segment boundary for per-segment speeds).
  std::vector<double> waypoint_mid_s;
};

// Smooths `waypoints` (≥ 2, no two consecutive equal, no turn within 0.05 rad of a U-turn).
// Throws std::invalid_argument naming the waypoint index when corners overlap or a segment
// is too short for its corners.
SmoothPath smooth_polyline(const std::vector<Eigen::Vector2d>& waypoints, double radius_m,
                           double clothoid_length_m, double ds = 0.01);

// Linear interpolation of the samples at arc length s (clamped to [0, length]).
PathSample path_at(const SmoothPath& path, double s);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_PATH_GEOMETRY_H_
