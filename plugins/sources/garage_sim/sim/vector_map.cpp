// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/vector_map.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <set>

namespace avm::sim {
namespace {

// Fixed-decimal number, never "-0.000...".
std::string num(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) {
    s.erase(0, 1);
  }
  return s;
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string point(const Eigen::Vector2d& p) {
  return "[" + num(p.x(), 4) + ", " + num(p.y(), 4) + "]";
}

const char* color_name(PaintColor color) {
  return color == PaintColor::kYellow ? "yellow" : "white";
}

std::string summary_json(const WorldSummary& s) {
  std::string out = "{\"length_m\": " + num(s.length_m, 3) + ", \"width_m\": " + num(s.width_m, 3);
  auto field = [&](const char* key, long long v) {
    out += ", \"" + std::string(key) + "\": " + std::to_string(v);
  };
  field("parking_aisles", s.parking_aisles);
  field("connector_aisles", s.connector_aisles);
  field("templates", s.templates);
  field("repeated_aisles", s.repeated_aisles);
  field("slots", s.slots);
  field("angled_slots", s.angled_slots);
  field("occupied_slots", s.occupied_slots);
  out += ", \"markings_per_class\": {";
  for (int c = 1; c <= 5; ++c) {
    out += std::string(c > 1 ? ", " : "") +
           quoted(marking_class_name(static_cast<MarkingClass>(c))) + ": " +
           std::to_string(s.markings_per_class[c]);
  }
  out += "}, \"markings_per_kind\": {";
  bool first = true;
  for (const auto& [kind, n] : s.markings_per_kind) {
    out += (first ? "" : ", ") + quoted(kind) + ": " + std::to_string(n);
    first = false;
  }
  out += "}";
  field("yellow_markings", s.yellow_markings);
  field("polygons", s.polygons);
  field("pillars", s.pillars);
  field("walls", s.walls);
  field("parked_cars", s.parked_cars);
  field("moving_vehicles", s.moving_vehicles);
  field("lamps", s.lamps);
  field("surveyed_points", s.surveyed_points);
  out += ", \"surveyed_points_per_type\": {";
  first = true;
  for (const auto& [type, n] : s.surveyed_points_per_type) {
    out += (first ? "" : ", ") + quoted(type) + ": " + std::to_string(n);
    first = false;
  }
  out += "}";
  field("road_nodes", s.road_nodes);
  field("road_edges", s.road_edges);
  out += ", \"longest_bare_aisle_m\": " + num(s.longest_bare_aisle_m, 3) + "}";
  return out;
}

}  // namespace

const char* marking_class_name(MarkingClass cls) {
  switch (cls) {
    case MarkingClass::kBackground:
      return "background";
    case MarkingClass::kLaneLine:
      return "lane_line";
    case MarkingClass::kParkingSlotLine:
      return "parking_slot_line";
    case MarkingClass::kZebraCrossing:
      return "zebra_crossing";
    case MarkingClass::kArrow:
      return "arrow";
    case MarkingClass::kOtherPaint:
      return "other_paint";
  }
  return "unknown";
}

WorldSummary summarize_world(const World& world) {
  WorldSummary s;
  s.length_m = world.length_m;
  s.width_m = world.width_m;
  std::map<int, int> template_size;
  for (const Aisle& aisle : world.aisles) {
    if (aisle.connector) {
      ++s.connector_aisles;
      continue;
    }
    ++s.parking_aisles;
    ++template_size[aisle.template_id];
  }
  s.templates = static_cast<int>(template_size.size());
  for (const auto& [id, n] : template_size) {
    s.repeated_aisles += n > 1 ? n : 0;
  }
  for (const Slot& slot : world.slots) {
    ++s.slots;
    s.angled_slots += std::abs(slot.angle - M_PI / 2) > 1e-6 ? 1 : 0;
    s.occupied_slots += slot.occupied ? 1 : 0;
  }
  std::set<int> painted_aisles;
  for (const Marking& m : world.markings) {
    ++s.markings_per_class[static_cast<int>(m.cls)];
    ++s.markings_per_kind[m.kind];
    s.yellow_markings += m.color == PaintColor::kYellow ? 1 : 0;
    s.polygons += static_cast<int>(m.polygons.size());
    painted_aisles.insert(m.aisle);
  }
  for (const Aisle& aisle : world.aisles) {
    if (painted_aisles.count(aisle.id) == 0) {
      s.longest_bare_aisle_m = std::max(s.longest_bare_aisle_m, (aisle.end - aisle.start).norm());
    }
  }
  for (const Box& box : world.boxes) {
    s.pillars += box.kind == Box::Kind::kPillar ? 1 : 0;
    s.walls += box.kind == Box::Kind::kWall ? 1 : 0;
    s.parked_cars += box.kind == Box::Kind::kParkedCar ? 1 : 0;
  }
  s.moving_vehicles = static_cast<int>(world.moving_vehicles.size());
  s.lamps = static_cast<int>(world.lamps.size());
  s.surveyed_points = static_cast<int>(world.surveyed_points.size());
  for (const SurveyedPoint& sp : world.surveyed_points) {
    ++s.surveyed_points_per_type[sp.type];
  }
  s.road_nodes = static_cast<int>(world.roads.nodes.size());
  s.road_edges = static_cast<int>(world.roads.edges.size());
  return s;
}

std::string world_summary_text(const WorldSummary& s) {
  std::string out = summary_json(s);
  // One "key: value" per line: unwrap the JSON object's top level.
  std::string lines;
  int depth = 0;
  for (size_t i = 1; i + 1 < out.size(); ++i) {
    const char c = out[i];
    depth += c == '{' ? 1 : (c == '}' ? -1 : 0);
    if (c == ',' && depth == 0) {
      lines += '\n';
      ++i;  // the space after the comma
      continue;
    }
    if (c != '"') {
      lines += c;
    }
  }
  return lines + "\n";
}

std::string vector_map_json(const World& world) {
  std::string out;
  out.reserve(256 + 160 * world.markings.size());
  out += "{\n\"format\": \"avm-slam-vector-map\", \"version\": 1, \"frame\": \"world\", ";
  out += "\"units\": \"m\",\n\"seed\": " + std::to_string(world.seed) + ",\n";
  out += "\"floor\": {\"length_m\": " + num(world.length_m, 3) +
         ", \"width_m\": " + num(world.width_m, 3) +
         ", \"ceiling_height_m\": " + num(world.ceiling_height_m, 3) + "},\n\"classes\": [";
  for (int c = 1; c <= 5; ++c) {
    out += std::string(c > 1 ? ", " : "") + "{\"id\": " + std::to_string(c) +
           ", \"name\": " + quoted(marking_class_name(static_cast<MarkingClass>(c))) + "}";
  }
  out += "],\n\"markings\": [";
  for (size_t i = 0; i < world.markings.size(); ++i) {
    const Marking& m = world.markings[i];
    out += std::string(i > 0 ? ",\n" : "\n") + "{\"id\": " + std::to_string(m.id) +
           ", \"class_id\": " + std::to_string(static_cast<int>(m.cls)) +
           ", \"class\": " + quoted(marking_class_name(m.cls)) + ", \"kind\": " + quoted(m.kind) +
           ", \"color\": " + quoted(color_name(m.color)) + ", \"paint\": " + num(m.paint, 3) +
           ", \"aisle\": " + std::to_string(m.aisle) + ", \"polygons\": [";
    for (size_t k = 0; k < m.polygons.size(); ++k) {
      out += k > 0 ? ", [" : "[";
      for (size_t v = 0; v < m.polygons[k].size(); ++v) {
        out += (v > 0 ? ", " : "") + point(m.polygons[k][v]);
      }
      out += "]";
    }
    out += "]}";
  }
  out += "\n],\n\"slots\": [";
  for (size_t i = 0; i < world.slots.size(); ++i) {
    const Slot& slot = world.slots[i];
    out += std::string(i > 0 ? ",\n" : "\n") + "{\"id\": " + std::to_string(slot.id) +
           ", \"aisle\": " + std::to_string(slot.aisle) +
           ", \"angle_deg\": " + num(slot.angle * 180.0 / M_PI, 3) +
           ", \"occupied\": " + (slot.occupied ? "true" : "false") + ", \"corners\": [";
    for (int c = 0; c < 4; ++c) {
      out += (c > 0 ? ", " : "") + point(slot.corners[c]);
    }
    out += "]}";
  }
  out += "\n],\n\"aisles\": [";
  for (size_t i = 0; i < world.aisles.size(); ++i) {
    const Aisle& a = world.aisles[i];
    out += std::string(i > 0 ? ",\n" : "\n") + "{\"id\": " + std::to_string(a.id) +
           ", \"connector\": " + (a.connector ? "true" : "false") +
           ", \"template_id\": " + std::to_string(a.template_id) +
           ", \"width_m\": " + num(a.width, 3) + ", \"start\": " + point(a.start) +
           ", \"end\": " + point(a.end) + "}";
  }
  out += "\n],\n\"surveyed_points\": [";
  for (size_t i = 0; i < world.surveyed_points.size(); ++i) {
    const SurveyedPoint& sp = world.surveyed_points[i];
    out += std::string(i > 0 ? ",\n" : "\n") + "{\"name\": " + quoted(sp.name) +
           ", \"class_id\": " + std::to_string(static_cast<int>(sp.cls)) +
           ", \"type\": " + quoted(sp.type) + ", \"x\": " + num(sp.position.x(), 4) +
           ", \"y\": " + num(sp.position.y(), 4) + "}";
  }
  out += "\n],\n\"summary\": " + summary_json(summarize_world(world)) + "\n}\n";
  return out;
}

std::string surveyed_points_csv(const World& world) {
  std::string out = "name,class_id,type,x_m,y_m\n";
  for (const SurveyedPoint& sp : world.surveyed_points) {
    out += sp.name + "," + std::to_string(static_cast<int>(sp.cls)) + "," + sp.type + "," +
           num(sp.position.x(), 4) + "," + num(sp.position.y(), 4) + "\n";
  }
  return out;
}

}  // namespace avm::sim
