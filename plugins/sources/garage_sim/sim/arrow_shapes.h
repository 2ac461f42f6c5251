// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Painted direction arrows as single concave polygons. Each shape is built in the arrow's
// frame: x along the direction of travel, y to the left, the bounding box centred on the
// origin. Shaft 0.3 m wide, heads 0.9 m wide and 1.0–1.2 m long; `length_m` (4–6 m) is the
// extent along x. Pure functions; thread-safe.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_ARROW_SHAPES_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_ARROW_SHAPES_H_

#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim {

enum class ArrowShape : uint8_t {
  kStraight = 0,
  kLeft = 1,
  kRight = 2,
  kStraightLeft = 3,
  kStraightRight = 4,
  kUTurn = 5,
};
constexpr int kArrowShapeCount = 6;

// The vector map's `kind` of the shape: "arrow_straight", "arrow_left", "arrow_right",
// "arrow_straight_left", "arrow_straight_right", "arrow_u_turn".
const char* arrow_kind(ArrowShape shape);

struct ArrowPolygon {
  Polygon polygon;    // simple, counter-clockwise, arrow frame [m]
  int tip_index = 0;  // the vertex of the main head's tip (the surveyed "arrow_tip")
};

// The arrow of `shape`, `length_m` long along x (4 ≤ length_m ≤ 6).
ArrowPolygon arrow_polygon(ArrowShape shape, double length_m);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_ARROW_SHAPES_H_
