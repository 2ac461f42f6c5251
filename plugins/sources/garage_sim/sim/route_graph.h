// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// World::roads as the route generator sees it (route_generator.cpp): directed edges (2e: a→b,
// 2e+1: b→a of World::roads.edges[e]) with their length [m], heading [rad, world] and whether
// they run along a connector aisle (bare floor); per directed edge the edges that may follow
// it and the corner each such turn cuts off the polyline; per directed edge the reverse parks
// into free slots beside it (plan_reverse_park, route_planner.h).
//
// A turn from e into f is allowed only where both edges leave room for the turn's tangent
// length and a right angle's at the edge's other end (conservative; smooth_polyline checks
// again); never a U-turn. (With turn_radius_m = 6 a right angle needs 7.03 m of edge, so the
// default garage's 13.9 m edges to its ring roads could not turn at both ends; the default
// 5.5 m needs 6.53 m.) Lengths of smoothed paths: a polyline's length minus the corner cuts
// (2·tangent − corner length, path_geometry.h) of its turns.
//
// Thread-safety: plain data after construction; make_route_graph only reads the World.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_ROUTE_GRAPH_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_ROUTE_GRAPH_H_

#include <cmath>
#include <utility>
#include <vector>

#include "plugins/sources/garage_sim/sim/route_planner.h"
#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim {

struct ParkOption {
  int slot = -1;           // World::slots index
  double along = 0.0;      // [m] edge start to the stop before reversing (ReversePark::along)
  double reverse_m = 0.0;  // [m] smoothed length of the reverse leg
  double penalty_m = 0.0;  // [m] preference: 20 m per occupied neighbour (a cramped park)
};

struct RouteGraph {
  std::vector<int> from, to;                              // node indices per directed edge
  std::vector<double> len;                                // [m]
  std::vector<double> heading;                            // [rad] world
  std::vector<bool> connector;                            // along a connector aisle
  std::vector<std::vector<std::pair<int, double>>> next;  // (f, corner cut [m]) per edge
  std::vector<std::vector<ParkOption>> parks;             // per edge; empty without parks
  double right_tangent_m = 0.0;  // [m] tangent length of a right-angle turn

  size_t size() const { return len.size(); }
  double turn(int e, int f) const { return std::remainder(heading[f] - heading[e], 2 * M_PI); }
  // Cut of the corner from e into f [m]; 0 where f does not follow e.
  double cut(int e, int f) const;
};

// Length a corner of `turn` [rad] cuts off the polyline [m] (0 for a straight continuation).
double corner_cut(double turn, double radius_m, double clothoid_length_m);

// The graph for `params` (turn_radius_m, clothoid_length_m; the parks only when reverse_park,
// with min_turn_radius_m and the park geometry).
RouteGraph make_route_graph(const World& world, const DriveParams& params);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_ROUTE_GRAPH_H_
