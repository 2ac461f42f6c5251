// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// An aisle template: everything about a parking aisle's markings that repeated aisles share
// (the world generator's `repetition`): slot angle and outline style, line widths, centre and
// edge lines, zebra crossings, stop lines, and where arrows and text lie and what they show.
// Wear is not part of it. Positions are in the aisle frame of AisleGeometry: x = s along the
// aisle from its start, y = l to the left of the centreline [m].
//
// Thread-safety: plain data and a pure function.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_AISLE_TEMPLATE_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_AISLE_TEMPLATE_H_

#include <string>
#include <vector>

#include "plugins/sources/garage_sim/sim/arrow_shapes.h"
#include "plugins/sources/garage_sim/sim/marking_geometry.h"
#include "plugins/sources/garage_sim/sim/rng.h"
#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim {

// The geometry every parking aisle of one garage shares, and where this one lies.
struct AisleGeometry {
  Placement2d T_world_aisle;  // aisle frame → world; aisle frame origin at the aisle's start
  double length = 99.0;       // [m] along s
  double width = 6.0;         // [m] drivable width; the slot rows' entries are at l = ±width/2
  double slot_width = 2.5;    // [m] across the slot axis
  double slot_depth = 5.3;    // [m] row depth across the aisle
  int slots_per_group = 3;
  double group_gap = 1.0;   // [m] between slot groups (pillars stand in it)
  double end_margin = 1.0;  // [m] from the aisle's ends to the first/last slot line
};

enum class CentreLine : uint8_t { kNone = 0, kDashed = 1, kSolid = 2 };

// An arrow or a text painted in a lane, centred at (s, l), facing +s (forward) or −s.
struct AisleItem {
  double s = 0.0;
  double l = 0.0;
  bool forward = true;
  bool is_text = false;
  ArrowShape shape = ArrowShape::kStraight;
  double size = 5.0;  // [m] arrow length or text height along s
  std::string text;
};

struct AisleTemplate {
  int id = 0;
  double slot_angle = M_PI / 2;   // [rad] slot axis to aisle axis
  double slot_line_width = 0.15;  // [m]
  bool closed_slots = true;       // the entry line is painted (else open "U" outlines)
  bool one_way = false;           // angled aisles are one way (+s)
  CentreLine centre = CentreLine::kDashed;
  PaintColor centre_color = PaintColor::kWhite;
  double lane_line_width = 0.15;  // [m] centre and edge lines
  bool edge_lines = false;        // solid lines 0.3 m inside both aisle edges
  bool zebra_start = false;       // a zebra crossing at s ∈ [0.8, 3.8]
  bool zebra_end = false;         // ... and at s ∈ [length − 3.8, length − 0.8]
  double stop_line_width = 0.35;  // [m] along s
  std::vector<AisleItem> items;   // arrows and texts, sorted by s
};

// The template `template_id` for aisles of `geometry` (its length and width), angled (60° or
// 45°) or perpendicular; all draws from `layout_rng` at frame = template_id.
AisleTemplate make_aisle_template(int template_id, bool angled, const AisleGeometry& geometry,
                                  const CounterRng& layout_rng);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_AISLE_TEMPLATE_H_
