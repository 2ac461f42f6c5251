// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Look-alike places: how often two places of the garage far apart show the same marking
// layout, which fools a loop detector that gates only by distance and match score.
//
// Places are sampled every `place_step_m` along every aisle's centreline (from place_step_m/2),
// each with a window the size of the BEV (14.25 m across × 17.18 m along the aisle, the
// window's "along" axis pointing from the aisle's start to its end). A place's layout is the
// class-aware occupancy of that window on a grid of `cell_m` cells laid in the window's own
// frame (a cell holds the class of the painted polygon covering its centre; missing paint is
// absent, worn paint counts). Two places match when they are more than `min_separation_m`
// apart and the class-aware IoU (cells of equal non-zero class / cells painted in either) of
// their grids reaches `min_iou` for some translation of one window by up to ±search_m along
// each axis in whole cells ("identical up to translation"). Places with fewer than
// `min_painted_cells` painted cells (bare floor) are counted but not compared.
//
// Cost: about 0.4 s for the default garage (bounds on the IoU from per-class cell counts and
// from row and column profiles skip most pairs and shifts before the bitwise comparison).
// Thread-safety: a pure function of (world, params).
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_LOOKALIKE_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_LOOKALIKE_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim {

struct LookalikeParams {
  double place_step_m = 5.0;       // [m] between places along an aisle centreline
  double window_across_m = 14.25;  // [m] the BEV's width
  double window_along_m = 17.18;   // [m] the BEV's length
  double cell_m = 0.10;            // [m] occupancy grid cell
  double min_iou = 0.8;            // class-aware IoU at which two layouts match
  double min_separation_m = 20.0;  // [m] places closer than this are not look-alikes
  double search_m = 0.3;           // [m] translation search per axis
  int min_painted_cells = 300;     // fewer painted cells: a bare place, not compared
  bool include_connectors = true;  // also sample ring roads and cross aisles
};

std::vector<std::string> validate_lookalike_params(const LookalikeParams& params);

struct LookalikePlace {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // [m] world
  double yaw = 0.0;                                  // [rad] of the window's along axis
  int aisle = -1;
  int painted_cells = 0;
};

struct LookalikePair {
  int a = 0, b = 0;  // indices into LookalikeReport::places, a < b
  double iou = 0.0;  // at the smallest translation (columns, then rows) that reached min_iou
};

struct LookalikeReport {
  std::vector<LookalikePlace> places;
  std::vector<LookalikePair> pairs;      // every matching pair, sorted by (a, b)
  int described_places = 0;              // places with ≥ min_painted_cells
  int bare_places = 0;                   // the others
  int places_with_lookalike = 0;         // described places in at least one pair
  double fraction_with_lookalike = 0.0;  // places_with_lookalike / described_places
  int cross_aisle_pairs = 0;             // pairs whose places lie in different aisles
};

// Throws std::invalid_argument if validate_lookalike_params(params) is not empty.
LookalikeReport find_lookalikes(const World& world, const LookalikeParams& params);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_LOOKALIKE_H_
