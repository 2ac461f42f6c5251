// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/world_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <queue>
#include <set>

#include "plugins/sources/garage_sim/sim/vector_map.h"
#include "tests/plugins/sources/garage_sim/world_test_util.h"

namespace avm::sim {
namespace {

using test::box_corners;
using test::distance_to_box;
using test::inside;

constexpr uint64_t kSeed = 7;

const World& default_world() {
  static const World world = generate_world(WorldParams{}, kSeed);
  return world;
}

bool overlaps(const Polygon& poly, const Box& box) {
  const auto corners = box_corners(box);
  const Polygon footprint(corners.begin(), corners.end());
  for (const Eigen::Vector2d& p : poly) {
    if (distance_to_box(box, p) < 1e-9) {
      return true;
    }
  }
  for (const Eigen::Vector2d& c : corners) {
    if (inside(poly, c, 0.0)) {
      return true;
    }
  }
  for (size_t i = 0; i < poly.size(); ++i) {
    for (size_t k = 0; k < 4; ++k) {
      if (test::segments_cross(poly[i], poly[(i + 1) % poly.size()], footprint[k],
                               footprint[(k + 1) % 4])) {
        return true;
      }
    }
  }
  return false;
}

TEST(WorldGenerator, DefaultGarageHasTheIssuesSizeAndSlots) {
  const auto t0 = std::chrono::steady_clock::now();
  const World world = generate_world(WorldParams{}, kSeed);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_DOUBLE_EQ(world.length_m, 220.0);
  EXPECT_DOUBLE_EQ(world.width_m, 110.0);
  EXPECT_GE(world.slots.size(), 430u);
  std::printf("generation %.1f ms\n%s", ms, world_summary_text(summarize_world(world)).c_str());
}

TEST(WorldGenerator, EveryClassColourArrowShapeAndTextAppear) {
  const WorldSummary s = summarize_world(default_world());
  for (int c = 1; c <= 5; ++c) {
    EXPECT_GT(s.markings_per_class[c], 0) << marking_class_name(static_cast<MarkingClass>(c));
  }
  EXPECT_GT(s.yellow_markings, 0);
  EXPECT_LT(s.yellow_markings, static_cast<int>(default_world().markings.size()));
  EXPECT_GT(s.angled_slots, 0);
  EXPECT_LT(s.angled_slots, s.slots);  // perpendicular in most aisles
  int arrow_kinds = 0;
  for (const auto& [kind, n] : s.markings_per_kind) {
    arrow_kinds += kind.rfind("arrow_", 0) == 0 ? 1 : 0;
  }
  EXPECT_GE(arrow_kinds, 3);
  for (const char* kind : {"text", "stop_line", "zebra_stripe", "lane_dashed", "slot_line"}) {
    EXPECT_GT(s.markings_per_kind.count(kind), 0u) << kind;
  }
}

TEST(WorldGenerator, PolygonsAreSimpleCounterClockwiseAndOnTheFloor) {
  const World& world = default_world();
  for (const Marking& m : world.markings) {
    ASSERT_FALSE(m.polygons.empty()) << m.id;
    EXPECT_GT(m.paint, 0.0);
    EXPECT_LE(m.paint, 1.0);
    for (const Polygon& poly : m.polygons) {
      ASSERT_GE(poly.size(), 3u);
      double twice_area = 0.0;
      for (size_t i = 0; i < poly.size(); ++i) {
        twice_area += test::cross(poly[i], poly[(i + 1) % poly.size()]);
        EXPECT_GE(poly[i].x(), 0.0);
        EXPECT_LE(poly[i].x(), world.length_m);
        EXPECT_GE(poly[i].y(), 0.0);
        EXPECT_LE(poly[i].y(), world.width_m);
      }
      EXPECT_GT(twice_area, 0.0) << "marking " << m.id << " " << m.kind;
      EXPECT_TRUE(test::is_simple(poly)) << "marking " << m.id << " " << m.kind;
    }
  }
}

TEST(WorldGenerator, MarkingsStayClearOfPillarsAndWalls) {
  const World& world = default_world();
  int checked = 0;
  for (const Box& box : world.boxes) {
    if (box.kind == Box::Kind::kParkedCar) {
      continue;
    }
    const double reach = box.half_size.norm() + 8.0;
    for (const Marking& m : world.markings) {
      for (const Polygon& poly : m.polygons) {
        if ((poly.front() - box.centre).cwiseAbs().maxCoeff() > reach &&
            box.kind == Box::Kind::kPillar) {
          continue;
        }
        ++checked;
        EXPECT_FALSE(overlaps(poly, box))
            << m.kind << " " << m.id << " vs box at " << box.centre.transpose();
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(WorldGenerator, SameSeedSameWorldOtherSeedOtherWorld) {
  const std::string a = vector_map_json(generate_world(WorldParams{}, 11));
  EXPECT_EQ(a, vector_map_json(generate_world(WorldParams{}, 11)));
  EXPECT_NE(a, vector_map_json(generate_world(WorldParams{}, 12)));
}

TEST(WorldGenerator, RepetitionZeroGivesEveryAisleItsOwnTemplate) {
  WorldParams params;
  params.repetition = 0.0;
  const WorldSummary s = summarize_world(generate_world(params, kSeed));
  EXPECT_EQ(s.repeated_aisles, 0);
  EXPECT_EQ(s.templates, s.parking_aisles);
  const WorldSummary d = summarize_world(default_world());
  EXPECT_GE(d.repeated_aisles, 5);  // 0.6 of 10 aisles
  EXPECT_LT(d.templates, d.parking_aisles);
}

// Repeated aisles are identical up to translation when wear is switched off.
TEST(WorldGenerator, RepeatedAislesAreIdenticalUpToTranslation) {
  WorldParams params;
  params.paint_wear = 0.0;
  params.missing_fraction = 0.0;
  params.partial_fraction = 0.0;
  const World world = generate_world(params, kSeed);
  std::map<int, std::vector<const Aisle*>> by_template;
  for (const Aisle& aisle : world.aisles) {
    if (!aisle.connector) {
      by_template[aisle.template_id].push_back(&aisle);
    }
  }
  int compared = 0;
  for (const auto& [tpl, aisles] : by_template) {
    for (size_t k = 1; k < aisles.size(); ++k) {
      const Eigen::Vector2d shift = aisles[k]->start - aisles[0]->start;
      std::vector<const Marking*> a, b;
      for (const Marking& m : world.markings) {
        (m.aisle == aisles[0]->id ? a : b).push_back(&m);
        if (m.aisle != aisles[0]->id && m.aisle != aisles[k]->id) {
          b.pop_back();
        }
      }
      ASSERT_EQ(a.size(), b.size());
      for (size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i]->kind, b[i]->kind);
        ASSERT_EQ(a[i]->polygons.size(), b[i]->polygons.size());
        for (size_t p = 0; p < a[i]->polygons.size(); ++p) {
          for (size_t v = 0; v < a[i]->polygons[p].size(); ++v) {
            EXPECT_LT((a[i]->polygons[p][v] + shift - b[i]->polygons[p][v]).norm(), 1e-9);
          }
        }
      }
      ++compared;
    }
  }
  EXPECT_GE(compared, 3);
}

TEST(WorldGenerator, SurveyedPointsLieOnPaintAndSpreadOverTheGarage) {
  const World& world = default_world();
  EXPECT_GE(world.surveyed_points.size(), 40u);
  EXPECT_LE(world.surveyed_points.size(), 80u);
  std::set<std::string> names, types;
  std::map<int, int> per_aisle;
  std::array<int, 4> per_quadrant{};
  for (const SurveyedPoint& sp : world.surveyed_points) {
    EXPECT_TRUE(names.insert(sp.name).second) << sp.name;
    types.insert(sp.type);
    bool on_paint = false;
    for (const Marking& m : world.markings) {
      for (const Polygon& poly : m.polygons) {
        on_paint = on_paint || (m.cls == sp.cls && inside(poly, sp.position, 1e-6));
      }
    }
    EXPECT_TRUE(on_paint) << sp.name;
    ++per_aisle[std::stoi(sp.name.substr(1, 2))];
    ++per_quadrant[(sp.position.x() > 0.5 * world.length_m ? 1 : 0) +
                   (sp.position.y() > 0.5 * world.width_m ? 2 : 0)];
    if (sp.type == "slot_corner") {
      const int slot = std::stoi(sp.name.substr(sp.name.find("slot") + 4, 3));
      const int corner = sp.name.back() - '0';
      EXPECT_LT((world.slots[slot].corners[corner] - sp.position).norm(), 1e-12) << sp.name;
    }
  }
  EXPECT_EQ(types,
            (std::set<std::string>{"arrow_tip", "slot_corner", "stop_line_end", "zebra_corner"}));
  for (const Aisle& aisle : world.aisles) {
    if (!aisle.connector) {
      EXPECT_GE(per_aisle[aisle.id], 3) << "aisle " << aisle.id;
    }
  }
  for (int q : per_quadrant) {
    EXPECT_GE(q, 5);
  }
}

TEST(WorldGenerator, RoadGraphIsConnectedDrivableAndHasBareStretches) {
  const World& world = default_world();
  const RoadGraph& g = world.roads;
  ASSERT_GE(g.nodes.size(), 2u);
  std::vector<std::vector<int>> adj(g.nodes.size());
  for (const auto& [a, b] : g.edges) {
    adj[a].push_back(b);
    adj[b].push_back(a);
    const Eigen::Vector2d pa = g.nodes[a], pb = g.nodes[b];
    const double len = (pb - pa).norm();
    for (double s = 0.0; s <= len; s += 0.5) {
      const Eigen::Vector2d p = pa + s / len * (pb - pa);
      EXPECT_GT(p.x(), 2.0);
      EXPECT_LT(p.x(), world.length_m - 2.0);
      EXPECT_GT(p.y(), 2.0);
      EXPECT_LT(p.y(), world.width_m - 2.0);
      for (const Box& box : world.boxes) {
        ASSERT_GT(distance_to_box(box, p), 1.5) << "edge " << a << "-" << b;
      }
    }
  }
  std::vector<bool> seen(g.nodes.size(), false);
  std::queue<int> todo;
  todo.push(0);
  seen[0] = true;
  while (!todo.empty()) {
    const int n = todo.front();
    todo.pop();
    for (int m : adj[n]) {
      if (!seen[m]) {
        seen[m] = true;
        todo.push(m);
      }
    }
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), true), static_cast<long>(g.nodes.size()));
  EXPECT_GE(summarize_world(world).longest_bare_aisle_m, 25.0);
}

TEST(WorldGenerator, ParkedCarsStandOnlyInOccupiedSlots) {
  const World& world = default_world();
  int cars = 0, occupied = 0;
  for (const Slot& slot : world.slots) {
    occupied += slot.occupied ? 1 : 0;
  }
  for (const Box& box : world.boxes) {
    if (box.kind != Box::Kind::kParkedCar) {
      continue;
    }
    ++cars;
    const Slot* home = nullptr;
    for (const Slot& slot : world.slots) {
      const Polygon outline(slot.corners.begin(), slot.corners.end());
      if (inside(outline, box.centre, 0.0)) {
        home = &slot;
      }
    }
    ASSERT_NE(home, nullptr) << box.centre.transpose();
    EXPECT_TRUE(home->occupied);
    const Polygon outline(home->corners.begin(), home->corners.end());
    for (const Eigen::Vector2d& c : box_corners(box)) {
      EXPECT_TRUE(inside(outline, c, 0.0)) << "car sticks out of slot " << home->id;
    }
  }
  EXPECT_EQ(cars, occupied);
  const double fraction = static_cast<double>(occupied) / world.slots.size();
  EXPECT_NEAR(fraction, 0.5, 0.07);
}

TEST(WorldGenerator, LampsHangInRowsAndVehiclesDriveInside) {
  const World& world = default_world();
  EXPECT_GT(world.lamps.size(), 200u);
  for (const Lamp& lamp : world.lamps) {
    EXPECT_DOUBLE_EQ(lamp.position.z(), world.ceiling_height_m);
    EXPECT_GT(lamp.intensity, 0.0);
  }
  ASSERT_EQ(world.moving_vehicles.size(), 3u);
  for (const MovingVehicle& v : world.moving_vehicles) {
    ASSERT_GE(v.path.size(), 2u);
    for (const Eigen::Vector2d& p : v.path) {
      EXPECT_GT(p.x(), 1.0);
      EXPECT_LT(p.x(), world.length_m - 1.0);
      EXPECT_GT(p.y(), 1.0);
      EXPECT_LT(p.y(), world.width_m - 1.0);
    }
  }
}

TEST(WorldGenerator, SmallGarageForTests) {
  WorldParams params;
  params.garage_length_m = 80.0;
  params.garage_width_m = 50.0;
  const World world = generate_world(params, kSeed);
  const WorldSummary s = summarize_world(world);
  EXPECT_EQ(s.parking_aisles, 4);
  EXPECT_GT(s.slots, 40);
  EXPECT_GT(world.surveyed_points.size(), 10u);
}

TEST(WorldGenerator, BadParametersAreRejectedNamingTheKey) {
  WorldParams params;
  params.repetition = 1.5;
  params.occupancy = -0.1;
  params.aisle_width_m = 2.0;
  const std::vector<std::string> errors = validate_world_params(params);
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0].rfind("aisle_width_m:", 0), 0u) << errors[0];
  EXPECT_EQ(errors[1].rfind("repetition:", 0), 0u) << errors[1];
  EXPECT_EQ(errors[2].rfind("occupancy:", 0), 0u) << errors[2];
  EXPECT_THROW(generate_world(params, kSeed), std::invalid_argument);

  WorldParams narrow;
  narrow.garage_width_m = 30.0;
  narrow.garage_length_m = 45.0;
  const std::vector<std::string> size_errors = validate_world_params(narrow);
  ASSERT_EQ(size_errors.size(), 2u);
  EXPECT_EQ(size_errors[0].rfind("garage_width_m: must be >=", 0), 0u) << size_errors[0];
  EXPECT_EQ(size_errors[1].rfind("garage_length_m: must be >=", 0), 0u) << size_errors[1];
  EXPECT_TRUE(validate_world_params(WorldParams{}).empty());
}

}  // namespace
}  // namespace avm::sim
