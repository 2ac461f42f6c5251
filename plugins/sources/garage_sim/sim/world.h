// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The simulated underground garage: everything static or scripted in the world frame, made
// procedurally from WorldParams and a seed (generate_world, world_generator.cpp).
//
// Frame `world`: x along the garage's length, y across, z up, origin at the floor's corner
// (0, 0); the floor is the rectangle [0, length_m] × [0, width_m] at z = 0. Units [m], [rad].
//
// The marking polygons are the ground truth "vector map" of every painted marking
// (docs/simulator.md): what the renderer paints and what evaluation compares maps against.
// Worn paint keeps its polygon with a lower `paint` reflectance; a missing segment is simply
// absent. Everything here is plain data; World is immutable once generated and may be read
// from any thread.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_WORLD_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_WORLD_H_

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace avm::sim {

// Semantic class ids: the default class table of DESIGN.md §5 (0 is bare floor).
enum class MarkingClass : uint8_t {
  kBackground = 0,
  kLaneLine = 1,
  kParkingSlotLine = 2,
  kZebraCrossing = 3,
  kArrow = 4,
  kOtherPaint = 5,  // stop lines, text
};

enum class PaintColor : uint8_t { kWhite = 0, kYellow = 1 };

// A simple polygon (not self-intersecting, may be concave), counter-clockwise, world frame.
using Polygon = std::vector<Eigen::Vector2d>;

struct Marking {
  int id = 0;
  MarkingClass cls = MarkingClass::kBackground;
  PaintColor color = PaintColor::kWhite;
  // What it is, for the vector map: "lane_solid", "lane_dashed", "slot_line", "zebra_stripe",
  // "arrow_straight", "arrow_left", "arrow_right", "arrow_straight_left",
  // "arrow_straight_right", "arrow_u_turn", "stop_line", "text".
  std::string kind;
  // One marking may be several polygons (a dashed line's dashes, a text's glyph strokes).
  std::vector<Polygon> polygons;
  double paint = 1.0;  // diffuse reflectance relative to fresh paint, (0, 1]; lower = worn
  int aisle = -1;      // the aisle it belongs to, -1 for none
};

// A vertical box standing on the floor (pillar, wall segment, parked car).
struct Box {
  enum class Kind : uint8_t { kPillar = 0, kWall = 1, kParkedCar = 2 };
  Kind kind = Kind::kPillar;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();     // [m] world
  double yaw = 0.0;                                     // [rad] of the box's x axis in world
  Eigen::Vector2d half_size = Eigen::Vector2d::Zero();  // [m] along its x and y axes
  double height = 0.0;                                  // [m]
  double albedo = 0.3;                                  // diffuse reflectance of its sides
};

// A car driving back and forth along a polyline at constant speed (reversing at the ends).
struct MovingVehicle {
  std::vector<Eigen::Vector2d> path;    // [m] world, ≥ 2 points
  double speed = 1.5;                   // [m/s]
  double phase_s = 0.0;                 // [s] time offset along the ping-pong cycle
  Eigen::Vector2d half_size{2.3, 0.9};  // [m]
  double height = 1.5;                  // [m]
  double albedo = 0.4;
};

// A ceiling lamp: a light tube of `length` along `yaw` at `position` (z = ceiling height).
struct Lamp {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // [m] world, centre of the tube
  double yaw = 0.0;                                    // [rad] tube direction
  double length = 1.2;                                 // [m]
  double intensity = 1.0;                              // relative radiant intensity
};

// A laser-surveyed point of a marking (the paper's Table II points).
struct SurveyedPoint {
  std::string name;  // unique, e.g. "A03-slot017-c2"
  MarkingClass cls = MarkingClass::kBackground;
  // "slot_corner", "arrow_tip", "zebra_corner", "stop_line_end", "lane_dash_end"
  std::string type;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // [m] world
};

// A driving aisle: a straight lane between two rows of slots, or a connector between aisles.
struct Aisle {
  int id = 0;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  // [m] world, centreline ends
  Eigen::Vector2d end = Eigen::Vector2d::Zero();
  double width = 6.0;      // [m] drivable width
  bool connector = false;  // true: a cross aisle / ring road segment, not lined by slots
  int template_id = -1;    // aisles with the same id ≥ 0 share their layout (repetition)
};

// A parking slot: its four corners (counter-clockwise, world), entry edge = corners 0–1.
struct Slot {
  int id = 0;
  int aisle = -1;
  std::array<Eigen::Vector2d, 4> corners;
  double angle = M_PI / 2;  // [rad] slot axis to aisle axis: π/2 perpendicular, else angled
  bool occupied = false;    // a parked car stands in it
};

// The drivable road graph: nodes at aisle ends and crossings, edges along aisle centrelines.
struct RoadGraph {
  std::vector<Eigen::Vector2d> nodes;      // [m] world
  std::vector<std::pair<int, int>> edges;  // node indices; straight, drivable both ways
};

struct World {
  uint64_t seed = 0;
  double length_m = 0.0;  // [m] floor extent in x
  double width_m = 0.0;   // [m] floor extent in y
  double ceiling_height_m = 2.8;
  std::vector<Marking> markings;
  std::vector<Box> boxes;
  std::vector<MovingVehicle> moving_vehicles;
  std::vector<Lamp> lamps;
  std::vector<Slot> slots;
  std::vector<Aisle> aisles;
  RoadGraph roads;
  std::vector<SurveyedPoint> surveyed_points;
};

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_WORLD_H_
