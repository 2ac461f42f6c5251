// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// generate_world: the procedural underground garage (World, world.h) from WorldParams and a
// seed. Deterministic: the same (params, seed) give the same World, bit for bit, on every
// machine (all randomness through CounterRng, rng.h); about 10 ms for the default garage.
//
// Layout (world frame of world.h, x along the length):
//   - Perimeter walls along the floor's edges. Inside them, from y = 0 upwards: the south ring
//     road, `n` parking bands, the north ring road. A parking band is a slot row, a driving
//     aisle, a slot row (all along x); neighbouring bands stand back to back with a 1 m gap
//     that holds the pillars. `n` is the most bands the width allows with ring roads at least
//     `ring_road_min_width_m` wide; the leftover width widens the ring roads.
//   - Cross aisles (along y) at both ends and `cross_aisles` in between split every band into
//     `cross_aisles + 1` equal segments: each segment is one parking aisle (Aisle, connector =
//     false). Ring roads and cross aisles are connector aisles (connector = true).
//   - Slots come in groups of `slots_per_group` with a 1 m gap between groups; a pillar stands
//     in each gap at the back of the row. The outermost rows are backed by interior walls, so
//     the south ring road and the cross aisles are long stretches of bare floor between walls
//     (only the north ring road carries a yellow dashed centre line).
//   - Every parking aisle follows an aisle template (slot angle, slot line width, open or
//     closed slot outlines, centre/edge lines, zebra crossings, stop lines, arrows, text).
//     `repetition` is the fraction of parking aisles that share their template with others:
//     identical up to translation and wear. Wear (paint reflectance, missing and partially
//     missing segments) is drawn per aisle, so repeated aisles differ only by it.
//   - The road graph: nodes at every crossing of a cross aisle's centreline with a ring road's
//     or parking aisle's centreline; edges along those centrelines (connected, clear of boxes).
//
// Marking geometry (what the vector map and the surveyed points mean):
//   - A slot's corners (Slot::corners) are the intersections of the centrelines of the painted
//     lines that bound it: the separator line's centreline with the back line's (corners 2, 3)
//     or with the entry line's (corners 0, 1; closed outlines only; in open outlines corners
//     0, 1 are the separator lines' end-points at the aisle edge). Separator lines end at the
//     inner edge of the back/entry line, so the lines' polygons abut and do not overlap.
//   - SurveyedPoint types: "slot_corner" = a Slot corner as above where both lines are painted
//     over at least 0.3 m around it (evaluation fits the two lines and intersects their
//     centrelines); "arrow_tip" = the arrow polygon's foremost vertex; "zebra_corner" = a
//     corner vertex of a zebra stripe rectangle; "stop_line_end" = the midpoint of a stop
//     line's short end edge (the end of its centreline). Every surveyed point belongs to a
//     painted (non-missing) marking.
//
// Thread-safety: generate_world is a pure function; call it from any thread.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_WORLD_GENERATOR_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_WORLD_GENERATOR_H_

#include <cstdint>
#include <string>
#include <vector>

#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim {

// Plain data; every field's key is the plugin parameter `world.<field>`.
struct WorldParams {
  double garage_length_m = 220.0;      // [m] floor extent along x (the aisles' direction)
  double garage_width_m = 110.0;       // [m] floor extent along y
  double ceiling_height_m = 2.8;       // [m] lamps hang here; pillars and walls reach it
  double aisle_width_m = 6.0;          // [m] drivable width of a parking aisle
  double ring_road_min_width_m = 7.0;  // [m] least width of the two ring roads along y = 0, W
  double cross_aisle_width_m = 7.0;    // [m] width of the cross aisles (along y)
  int cross_aisles = 1;                // interior cross aisles (besides the two at the ends)
  double slot_width_m = 2.5;           // [m] slot pitch measured across the slot axis
  double slot_depth_m = 5.3;           // [m] slot row depth, measured across the aisle
  int slots_per_group = 3;             // slots between two pillars
  double angled_aisle_fraction = 0.2;  // fraction of parking aisles with angled slots
  double repetition = 0.6;             // fraction of parking aisles identical to another up to wear
  double occupancy = 0.5;              // fraction of slots holding a parked car (box)
  int moving_vehicles = 3;             // cars driving back and forth along aisles
  double paint_wear = 0.6;             // paint reflectance is uniform in [1 - paint_wear, 1]
  double missing_fraction = 0.05;      // chance that a painted segment is entirely missing
  double partial_fraction = 0.05;      // chance that a painted segment is partly missing
  double lamp_spacing_m = 6.0;         // [m] between ceiling lamps along an aisle
  double lamp_jitter = 0.15;           // relative std. dev. of lamp intensity
  double lamp_failure_fraction = 0.05;  // fraction of lamps that are dark (left out)
  int surveyed_points_per_aisle = 6;    // surveyed points per parking aisle (fewer if absent)
};

// Every problem with `params`, each naming its key ("garage_width_m: must be ≥ 31.2 for one
// parking band"); empty when valid.
std::vector<std::string> validate_world_params(const WorldParams& params);

// The garage for (params, seed). Throws std::invalid_argument listing every problem if
// validate_world_params(params) is not empty.
World generate_world(const WorldParams& params, uint64_t seed);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_WORLD_GENERATOR_H_
