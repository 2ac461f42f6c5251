// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/world_generator.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "plugins/sources/garage_sim/sim/aisle_markings.h"
#include "plugins/sources/garage_sim/sim/aisle_template.h"
#include "plugins/sources/garage_sim/sim/garage_occupants.h"
#include "plugins/sources/garage_sim/sim/rng.h"
#include "plugins/sources/garage_sim/sim/surveyed_points.h"

namespace avm::sim {
namespace {

constexpr double kWallThickness = 0.3;         // [m] perimeter walls
constexpr double kBackGap = 1.0;               // [m] between back-to-back slot rows (pillars)
constexpr double kMinSegment = 25.0;           // [m] least parking aisle length
constexpr uint64_t kAssignFrame = 1ULL << 32;  // kLayout frames above the template ids
constexpr uint64_t kAngleFrame = kAssignFrame + 1;

// Where bands, segments, ring roads and cross aisles lie (see world_generator.h).
struct Layout {
  int bands = 0;
  int segments = 0;
  double ring_width = 0.0;
  double segment_length = 0.0;
  std::vector<double> band_y;   // parking aisle centrelines
  std::vector<double> cross_x;  // cross aisle centrelines, segments + 1
  double ring_south_y = 0.0, ring_north_y = 0.0;
};

double band_depth(const WorldParams& p) { return 2.0 * p.slot_depth_m + p.aisle_width_m; }

double min_width(const WorldParams& p) {
  return 2.0 * kWallThickness + 2.0 * p.ring_road_min_width_m + band_depth(p);
}

double min_length(const WorldParams& p) {
  const int segments = p.cross_aisles + 1;
  return 2.0 * kWallThickness + (segments + 1) * p.cross_aisle_width_m + segments * kMinSegment;
}

Layout plan_layout(const WorldParams& p) {
  Layout lay;
  const double inner_w = p.garage_width_m - 2.0 * kWallThickness;
  lay.bands = static_cast<int>(std::floor((inner_w - 2.0 * p.ring_road_min_width_m + kBackGap) /
                                          (band_depth(p) + kBackGap)));
  lay.ring_width = 0.5 * (inner_w - lay.bands * band_depth(p) - (lay.bands - 1) * kBackGap);
  lay.ring_south_y = kWallThickness + 0.5 * lay.ring_width;
  lay.ring_north_y = p.garage_width_m - kWallThickness - 0.5 * lay.ring_width;
  for (int k = 0; k < lay.bands; ++k) {
    lay.band_y.push_back(kWallThickness + lay.ring_width + p.slot_depth_m + 0.5 * p.aisle_width_m +
                         k * (band_depth(p) + kBackGap));
  }
  lay.segments = p.cross_aisles + 1;
  const double cw = p.cross_aisle_width_m;
  lay.segment_length =
      (p.garage_length_m - 2.0 * kWallThickness - (lay.segments + 1) * cw) / lay.segments;
  for (int j = 0; j <= lay.segments; ++j) {
    lay.cross_x.push_back(kWallThickness + 0.5 * cw + j * (cw + lay.segment_length));
  }
  return lay;
}

void check_range(std::vector<std::string>* errors, const char* key, double value, double lo,
                 double hi, const char* unit = "") {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream os;
    os << key << ": must be in [" << lo << ", " << hi << "]" << unit << ", got " << value;
    errors->push_back(os.str());
  }
}

// Template of every parking aisle: `repetition`·N aisles (at least 2 when any) share
// templates in groups of about 3; the rest have one each.
std::vector<int> assign_templates(int n, double repetition, const CounterRng& rng) {
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return rng.bits(kAssignFrame, static_cast<uint64_t>(a)) <
           rng.bits(kAssignFrame, static_cast<uint64_t>(b));
  });
  int repeated = static_cast<int>(std::lround(repetition * n));
  if (repeated == 1) {
    repeated = n >= 2 ? 2 : 0;
  }
  const int groups = repeated > 0 ? std::max(1, repeated / 3) : 0;
  std::vector<int> tpl(n);
  for (int i = 0; i < n; ++i) {
    tpl[order[i]] = i < repeated ? i % groups : groups + (i - repeated);
  }
  return tpl;
}

void add_box(World* world, Box::Kind kind, const Eigen::Vector2d& centre,
             const Eigen::Vector2d& half, double albedo) {
  Box box;
  box.kind = kind;
  box.centre = centre;
  box.half_size = half;
  box.height = world->ceiling_height_m;
  box.albedo = albedo;
  world->boxes.push_back(box);
}

// Perimeter walls, pillars in the gaps behind slot groups, interior walls behind the
// outermost rows (which make the south ring road and the cross aisles bare corridors).
void add_structure(const WorldParams& p, const Layout& lay,
                   const std::vector<std::vector<double>>& pillar_s, World* world) {
  const double L = p.garage_length_m, W = p.garage_width_m, t = 0.5 * kWallThickness;
  add_box(world, Box::Kind::kWall, {0.5 * L, t}, {0.5 * L, t}, 0.4);
  add_box(world, Box::Kind::kWall, {0.5 * L, W - t}, {0.5 * L, t}, 0.4);
  add_box(world, Box::Kind::kWall, {t, 0.5 * W}, {t, 0.5 * W - 2 * t}, 0.4);
  add_box(world, Box::Kind::kWall, {L - t, 0.5 * W}, {t, 0.5 * W - 2 * t}, 0.4);
  const double back = 0.5 * p.aisle_width_m + p.slot_depth_m + 0.5 * kBackGap;
  for (int k = 0; k < lay.bands; ++k) {
    for (int j = 0; j < lay.segments; ++j) {
      const double x0 = lay.cross_x[j] + 0.5 * p.cross_aisle_width_m;
      const auto& gaps = pillar_s[k * lay.segments + j];
      // Pillars behind the lower row of every band and behind the top band's upper row.
      for (int side = -1; side <= (k + 1 == lay.bands ? 1 : -1); side += 2) {
        const double y = lay.band_y[k] + side * back;
        for (double s : gaps) {
          add_box(world, Box::Kind::kPillar, {x0 + s, y}, {0.3, 0.3}, 0.55);
        }
        if ((k == 0 && side < 0) || (k + 1 == lay.bands && side > 0)) {
          add_box(world, Box::Kind::kWall, {x0 + 0.5 * lay.segment_length, y},
                  {0.5 * lay.segment_length, 0.1}, 0.45);
        }
      }
    }
  }
}

void add_road_graph(const Layout& lay, World* world) {
  std::vector<double> ys = {lay.ring_south_y};
  ys.insert(ys.end(), lay.band_y.begin(), lay.band_y.end());
  ys.push_back(lay.ring_north_y);
  const int ny = static_cast<int>(ys.size());
  for (double x : lay.cross_x) {
    for (double y : ys) {
      world->roads.nodes.emplace_back(x, y);
    }
  }
  for (int j = 0; j <= lay.segments; ++j) {
    for (int k = 0; k < ny; ++k) {
      if (k + 1 < ny) {
        world->roads.edges.emplace_back(j * ny + k, j * ny + k + 1);
      }
      if (j < lay.segments) {
        world->roads.edges.emplace_back(j * ny + k, (j + 1) * ny + k);
      }
    }
  }
}

void add_connectors(const WorldParams& p, const Layout& lay, World* world) {
  const double x0 = lay.cross_x.front(), x1 = lay.cross_x.back();
  int id = static_cast<int>(world->aisles.size());
  for (double y : {lay.ring_south_y, lay.ring_north_y}) {
    Aisle ring;
    ring.id = id++;
    ring.start = {x0, y};
    ring.end = {x1, y};
    ring.width = lay.ring_width;
    ring.connector = true;
    world->aisles.push_back(ring);
  }
  for (double x : lay.cross_x) {
    Aisle cross;
    cross.id = id++;
    cross.start = {x, lay.ring_south_y};
    cross.end = {x, lay.ring_north_y};
    cross.width = p.cross_aisle_width_m;
    cross.connector = true;
    world->aisles.push_back(cross);
  }
  // The north ring road carries a yellow dashed centre line; the others stay bare.
  const Aisle& north = world->aisles[world->aisles.size() - lay.cross_x.size() - 1];
  PaintWear wear(world->seed, north.id, p.paint_wear, p.missing_fraction, p.partial_fraction);
  paint_lane_line(true, PaintColor::kYellow, 0.0, x1 - x0, 0.0, 0.15, Placement2d{north.start, 0.0},
                  north.id, &wear, &world->markings);
}

}  // namespace

std::vector<std::string> validate_world_params(const WorldParams& p) {
  std::vector<std::string> e;
  check_range(&e, "garage_length_m", p.garage_length_m, 40.0, 2000.0, " m");
  check_range(&e, "garage_width_m", p.garage_width_m, 30.0, 1000.0, " m");
  check_range(&e, "ceiling_height_m", p.ceiling_height_m, 2.2, 6.0, " m");
  check_range(&e, "aisle_width_m", p.aisle_width_m, 5.0, 9.0, " m");
  check_range(&e, "ring_road_min_width_m", p.ring_road_min_width_m, 5.0, 20.0, " m");
  check_range(&e, "cross_aisle_width_m", p.cross_aisle_width_m, 5.0, 20.0, " m");
  check_range(&e, "cross_aisles", p.cross_aisles, 0, 10);
  check_range(&e, "slot_width_m", p.slot_width_m, 2.0, 3.5, " m");
  check_range(&e, "slot_depth_m", p.slot_depth_m, 4.8, 6.5, " m");
  check_range(&e, "slots_per_group", p.slots_per_group, 1, 6);
  check_range(&e, "angled_aisle_fraction", p.angled_aisle_fraction, 0.0, 1.0);
  check_range(&e, "repetition", p.repetition, 0.0, 1.0);
  check_range(&e, "occupancy", p.occupancy, 0.0, 0.95);
  check_range(&e, "moving_vehicles", p.moving_vehicles, 0, 50);
  check_range(&e, "paint_wear", p.paint_wear, 0.0, 0.9);
  check_range(&e, "missing_fraction", p.missing_fraction, 0.0, 0.5);
  check_range(&e, "partial_fraction", p.partial_fraction, 0.0, 0.5);
  check_range(&e, "lamp_spacing_m", p.lamp_spacing_m, 2.0, 30.0, " m");
  check_range(&e, "lamp_jitter", p.lamp_jitter, 0.0, 0.5);
  check_range(&e, "lamp_failure_fraction", p.lamp_failure_fraction, 0.0, 0.5);
  check_range(&e, "surveyed_points_per_aisle", p.surveyed_points_per_aisle, 0, 50);
  if (!e.empty()) {
    return e;  // the derived checks below assume sane values
  }
  if (p.garage_width_m < min_width(p)) {
    std::ostringstream os;
    os << "garage_width_m: must be >= " << min_width(p)
       << " m for one parking band with ring roads of ring_road_min_width_m, got "
       << p.garage_width_m;
    e.push_back(os.str());
  }
  if (p.garage_length_m < min_length(p)) {
    std::ostringstream os;
    os << "garage_length_m: must be >= " << min_length(p)
       << " m for cross_aisles + 1 = " << p.cross_aisles + 1 << " parking aisles of " << kMinSegment
       << " m, got " << p.garage_length_m;
    e.push_back(os.str());
  }
  return e;
}

World generate_world(const WorldParams& p, uint64_t seed) {
  const std::vector<std::string> errors = validate_world_params(p);
  if (!errors.empty()) {
    std::string message = "invalid world parameters:";
    for (const std::string& error : errors) {
      message += "\n  " + error;
    }
    throw std::invalid_argument(message);
  }
  World world;
  world.seed = seed;
  world.length_m = p.garage_length_m;
  world.width_m = p.garage_width_m;
  world.ceiling_height_m = p.ceiling_height_m;
  const Layout lay = plan_layout(p);
  const CounterRng layout_rng(seed, RngStream::kLayout);

  const int n = lay.bands * lay.segments;
  const std::vector<int> tpl_of = assign_templates(n, p.repetition, layout_rng);
  const int n_templates = *std::max_element(tpl_of.begin(), tpl_of.end()) + 1;
  std::vector<int> tpl_size(n_templates, 0);
  for (int t : tpl_of) {
    ++tpl_size[t];
  }
  // Angled templates, in a random order, until their aisles reach the angled fraction.
  std::vector<int> tpl_order(n_templates);
  std::iota(tpl_order.begin(), tpl_order.end(), 0);
  std::sort(tpl_order.begin(), tpl_order.end(), [&](int a, int b) {
    return layout_rng.bits(kAngleFrame, static_cast<uint64_t>(a)) <
           layout_rng.bits(kAngleFrame, static_cast<uint64_t>(b));
  });
  const int angled_target = static_cast<int>(std::lround(p.angled_aisle_fraction * n));
  std::vector<bool> angled(n_templates, false);
  for (int i = 0, count = 0; i < n_templates && count < angled_target; ++i) {
    angled[tpl_order[i]] = true;
    count += tpl_size[tpl_order[i]];
  }

  AisleGeometry geometry;
  geometry.length = lay.segment_length;
  geometry.width = p.aisle_width_m;
  geometry.slot_width = p.slot_width_m;
  geometry.slot_depth = p.slot_depth_m;
  geometry.slots_per_group = p.slots_per_group;
  std::vector<AisleTemplate> templates;
  templates.reserve(n_templates);
  for (int t = 0; t < n_templates; ++t) {
    templates.push_back(make_aisle_template(t, angled[t], geometry, layout_rng));
  }

  std::vector<std::vector<double>> pillar_s(n);
  std::vector<AislePaint> paints;
  for (int k = 0; k < lay.bands; ++k) {
    for (int j = 0; j < lay.segments; ++j) {
      const int id = k * lay.segments + j;
      Aisle aisle;
      aisle.id = id;
      aisle.start = {lay.cross_x[j] + 0.5 * p.cross_aisle_width_m, lay.band_y[k]};
      aisle.end = aisle.start + Eigen::Vector2d(lay.segment_length, 0.0);
      aisle.width = p.aisle_width_m;
      aisle.template_id = tpl_of[id];
      world.aisles.push_back(aisle);
      geometry.T_world_aisle = Placement2d{aisle.start, 0.0};
      PaintWear wear(seed, id, p.paint_wear, p.missing_fraction, p.partial_fraction);
      paints.push_back(paint_aisle(templates[tpl_of[id]], geometry, id,
                                   static_cast<int>(world.slots.size()), &wear));
      AislePaint& paint = paints.back();
      world.markings.insert(world.markings.end(), paint.markings.begin(), paint.markings.end());
      world.slots.insert(world.slots.end(), paint.slots.begin(), paint.slots.end());
      pillar_s[id] = paint.pillar_s;
    }
  }
  add_connectors(p, lay, &world);
  for (size_t i = 0; i < world.markings.size(); ++i) {
    world.markings[i].id = static_cast<int>(i);
  }
  add_structure(p, lay, pillar_s, &world);
  add_road_graph(lay, &world);
  add_parked_cars(p.occupancy, seed, &world);
  add_moving_vehicles(p.moving_vehicles, seed, &world);
  add_lamps(p.lamp_spacing_m, p.lamp_jitter, p.lamp_failure_fraction, seed, &world);
  for (int id = 0; id < n; ++id) {
    choose_surveyed_points(paints[id], id, p.surveyed_points_per_aisle, seed, &world);
  }
  return world;
}

}  // namespace avm::sim
