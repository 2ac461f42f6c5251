// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Writers of the garage's ground truth map: the vector map (JSON), the surveyed points (CSV)
// and a summary of the world for docs. Pure functions of a World; output is deterministic
// (fixed formatting, no locale, no clock), so equal worlds give byte-identical strings.
//
// Vector map format (JSON, UTF-8, one object):
//   {
//     "format": "avm-slam-vector-map", "version": 1,
//     "frame": "world", "units": "m",   // world frame of world.h: floor [0, L] × [0, W], z up
//     "seed": <uint64>,
//     "floor": {"length_m": L, "width_m": W, "ceiling_height_m": H},
//     "classes": [{"id": 1, "name": "lane_line"}, {"id": 2, "name": "parking_slot_line"},
//                 {"id": 3, "name": "zebra_crossing"}, {"id": 4, "name": "arrow"},
//                 {"id": 5, "name": "other_paint"}],       // DESIGN.md §5 default ids
//     "markings": [                                        // every painted marking
//       {"id": <int, 0..n-1>, "class_id": <1..5>, "class": <name above>,
//        "kind": "lane_solid" | "lane_dashed" | "slot_line" | "zebra_stripe" |
//                "arrow_straight" | "arrow_left" | "arrow_right" | "arrow_straight_left" |
//                "arrow_straight_right" | "arrow_u_turn" | "stop_line" | "text",
//        "color": "white" | "yellow",
//        "paint": <reflectance relative to fresh paint, (0, 1], 3 decimals>,
//        "aisle": <aisle id, -1 for none>,
//        "polygons": [[[x, y], ...], ...]}],   // [m], 4 decimals; each simple and CCW, not
//                                              // closed (last vertex ≠ first); a marking is
//                                              // the union of its polygons; missing paint is
//                                              // absent, worn paint keeps its polygon
//     "slots": [{"id", "aisle", "angle_deg": <slot axis to aisle axis>, "occupied": <bool>,
//                "corners": [[x, y] × 4]}],     // CCW, entry edge = corners 0–1; corners are
//                                               // the painted lines' centreline intersections
//     "aisles": [{"id", "connector": <bool>, "template_id": <int, -1 for connectors>,
//                 "width_m", "start": [x, y], "end": [x, y]}],   // centreline ends
//     "surveyed_points": [{"name", "class_id", "type", "x", "y"}],  // as surveyed_points_csv
//     "summary": {<the WorldSummary fields below, same names>}
//   }
// Markings are listed by id; all numbers are written with fixed decimals.
//
// Surveyed points CSV: header `name,class_id,type,x_m,y_m`, then one line per point in
// World::surveyed_points order, coordinates [m] with 4 decimals (types in world_generator.h).
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_VECTOR_MAP_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_VECTOR_MAP_H_

#include <array>
#include <map>
#include <string>

#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim {

// The vector map's name of a class id ("lane_line", ..., "other_paint"; "background").
const char* marking_class_name(MarkingClass cls);

struct WorldSummary {
  double length_m = 0.0, width_m = 0.0;
  int parking_aisles = 0;    // aisles lined by slots
  int connector_aisles = 0;  // ring roads and cross aisles
  int templates = 0;         // distinct templates among parking aisles
  int repeated_aisles = 0;   // parking aisles whose template another aisle shares
  int slots = 0;
  int angled_slots = 0;
  int occupied_slots = 0;
  std::array<int, 6> markings_per_class{};  // index = class id
  std::map<std::string, int> markings_per_kind;
  int yellow_markings = 0;
  int polygons = 0;
  int pillars = 0, walls = 0, parked_cars = 0, moving_vehicles = 0, lamps = 0;
  int surveyed_points = 0;
  std::map<std::string, int> surveyed_points_per_type;
  int road_nodes = 0, road_edges = 0;
  double longest_bare_aisle_m = 0.0;  // [m] longest aisle (centreline) with no marking
};

WorldSummary summarize_world(const World& world);

// The summary as "key: value" lines, for docs and logs.
std::string world_summary_text(const WorldSummary& summary);

std::string vector_map_json(const World& world);

std::string surveyed_points_csv(const World& world);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_VECTOR_MAP_H_
