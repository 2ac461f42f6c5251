// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/vector_map.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "plugins/sources/garage_sim/sim/world_generator.h"

namespace avm::sim {
namespace {

constexpr uint64_t kSeed = 7;

const World& small_world() {
  static const World world = [] {
    WorldParams params;
    params.garage_length_m = 80.0;
    params.garage_width_m = 50.0;
    return generate_world(params, kSeed);
  }();
  return world;
}

TEST(VectorMap, JsonHoldsEveryMarkingWithItsPolygons) {
  const World& world = small_world();
  const nlohmann::json map = nlohmann::json::parse(vector_map_json(world));
  EXPECT_EQ(map["format"], "avm-slam-vector-map");
  EXPECT_EQ(map["version"], 1);
  EXPECT_EQ(map["seed"], kSeed);
  EXPECT_DOUBLE_EQ(map["floor"]["length_m"].get<double>(), 80.0);
  ASSERT_EQ(map["classes"].size(), 5u);
  EXPECT_EQ(map["classes"][1]["name"], "parking_slot_line");
  ASSERT_EQ(map["markings"].size(), world.markings.size());
  for (size_t i = 0; i < world.markings.size(); ++i) {
    const Marking& m = world.markings[i];
    const nlohmann::json& j = map["markings"][i];
    EXPECT_EQ(j["id"], m.id);
    EXPECT_EQ(j["class_id"], static_cast<int>(m.cls));
    EXPECT_EQ(j["class"], marking_class_name(m.cls));
    EXPECT_EQ(j["kind"], m.kind);
    EXPECT_EQ(j["color"], m.color == PaintColor::kYellow ? "yellow" : "white");
    EXPECT_NEAR(j["paint"].get<double>(), m.paint, 5e-4);
    EXPECT_EQ(j["aisle"], m.aisle);
    ASSERT_EQ(j["polygons"].size(), m.polygons.size());
    for (size_t k = 0; k < m.polygons.size(); ++k) {
      ASSERT_EQ(j["polygons"][k].size(), m.polygons[k].size());
      for (size_t v = 0; v < m.polygons[k].size(); ++v) {
        EXPECT_NEAR(j["polygons"][k][v][0].get<double>(), m.polygons[k][v].x(), 5e-5);
        EXPECT_NEAR(j["polygons"][k][v][1].get<double>(), m.polygons[k][v].y(), 5e-5);
      }
    }
  }
  EXPECT_EQ(map["slots"].size(), world.slots.size());
  EXPECT_EQ(map["aisles"].size(), world.aisles.size());
  EXPECT_EQ(map["surveyed_points"].size(), world.surveyed_points.size());
  EXPECT_EQ(map["summary"]["slots"], world.slots.size());
}

TEST(VectorMap, SurveyedPointsCsvHasTheHeaderAndOneLinePerPoint) {
  const World& world = small_world();
  std::istringstream csv(surveyed_points_csv(world));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line, "name,class_id,type,x_m,y_m");
  size_t n = 0;
  while (std::getline(csv, line)) {
    const SurveyedPoint& sp = world.surveyed_points.at(n++);
    std::istringstream fields(line);
    std::string name, cls, type, x, y;
    std::getline(fields, name, ',');
    std::getline(fields, cls, ',');
    std::getline(fields, type, ',');
    std::getline(fields, x, ',');
    std::getline(fields, y, ',');
    EXPECT_EQ(name, sp.name);
    EXPECT_EQ(std::stoi(cls), static_cast<int>(sp.cls));
    EXPECT_EQ(type, sp.type);
    EXPECT_NEAR(std::stod(x), sp.position.x(), 5e-5);
    EXPECT_NEAR(std::stod(y), sp.position.y(), 5e-5);
  }
  EXPECT_EQ(n, world.surveyed_points.size());
}

TEST(VectorMap, SummaryCountsWhatTheWorldHolds) {
  const World& world = small_world();
  const WorldSummary s = summarize_world(world);
  int markings = 0;
  for (int n : s.markings_per_class) {
    markings += n;
  }
  EXPECT_EQ(markings, static_cast<int>(world.markings.size()));
  EXPECT_EQ(s.slots, static_cast<int>(world.slots.size()));
  EXPECT_EQ(s.parking_aisles + s.connector_aisles, static_cast<int>(world.aisles.size()));
  const std::string text = world_summary_text(s);
  EXPECT_NE(text.find("slots: " + std::to_string(s.slots) + "\n"), std::string::npos) << text;
  EXPECT_NE(text.find("parking_aisles: 4\n"), std::string::npos) << text;
}

}  // namespace
}  // namespace avm::sim
