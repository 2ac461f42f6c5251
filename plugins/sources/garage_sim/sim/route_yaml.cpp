// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The route file reader (read_route_yaml, declared in route_planner.h; format documented
// there). Every error names file:line:col (1-based, from yaml-cpp's Mark) and the key.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

#include "plugins/sources/garage_sim/sim/route_planner.h"

namespace avm::sim {
namespace {

[[noreturn]] void fail(const std::string& file, const YAML::Node& node, const std::string& key,
                       const std::string& what) {
  const YAML::Mark m = node.Mark();
  throw std::runtime_error(file + ":" + std::to_string(m.line + 1) + ":" +
                           std::to_string(m.column + 1) + ": " + key + ": " + what);
}

double number(const std::string& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) {
    fail(file, node, key, "expected a number");
  }
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    fail(file, node, key, "expected a number, got '" + node.Scalar() + "'");
  }
}

bool in_some_aisle(const World& world, const Eigen::Vector2d& p) {
  for (const Aisle& a : world.aisles) {
    const Eigen::Vector2d d = a.end - a.start;
    const double l = d.norm();
    if (l < 1e-9) {
      continue;
    }
    const Eigen::Vector2d u = d / l;
    const double along = (p - a.start).dot(u);
    const double across = u.x() * (p - a.start).y() - u.y() * (p - a.start).x();
    const double half = 0.5 * a.width;
    if (along >= -half && along <= l + half && std::abs(across) <= half) {
      return true;
    }
  }
  return false;
}

}  // namespace

RouteSpec read_route_yaml(const World& world, const std::string& path, const DriveParams& params) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot read the route file");
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                             std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) {
    fail(path, root, "route", "expected a map with route_version and steps");
  }
  RouteSpec spec;
  spec.stand_still_s = params.stand_still_s;
  double cruise = 0.5 * (params.cruise_speed_min_mps + params.cruise_speed_max_mps);
  bool have_version = false, have_steps = false;
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    const YAML::Node& v = kv.second;
    if (key == "route_version") {
      if (number(path, v, key) != 1.0) {
        fail(path, v, key, "only version 1 is known");
      }
      have_version = true;
    } else if (key == "stand_still_s") {
      spec.stand_still_s = number(path, v, key);
      if (spec.stand_still_s < 3.0) {
        fail(path, v, key, "must be ≥ 3");
      }
    } else if (key == "cruise_speed_mps") {
      cruise = number(path, v, key);
      if (cruise < params.min_speed_mps || cruise > params.max_speed_mps) {
        fail(path, v, key, "must be in [min_speed_mps, max_speed_mps]");
      }
    } else if (key == "steps") {
      have_steps = true;
    } else {
      fail(path, kv.first, key,
           "unknown key (expected route_version, stand_still_s, "
           "cruise_speed_mps, steps)");
    }
  }
  if (!have_version) {
    fail(path, root, "route_version", "missing");
  }
  if (!have_steps || !root["steps"].IsSequence()) {
    fail(path, have_steps ? root["steps"] : root, "steps", "missing or not a list");
  }
  const YAML::Node steps = root["steps"];
  for (size_t i = 0; i < steps.size(); ++i) {
    const YAML::Node step = steps[i];
    const std::string key = "steps[" + std::to_string(i) + "]";
    if (spec.park_slot >= 0) {
      fail(path, step, key, "nothing may follow reverse_park");
    }
    if (step.IsSequence()) {
      if (step.size() != 2) {
        fail(path, step, key, "a waypoint is [x, y]");
      }
      const Eigen::Vector2d p(number(path, step[0], key + "[0]"),
                              number(path, step[1], key + "[1]"));
      if (!in_some_aisle(world, p)) {
        fail(path, step, key,
             "waypoint (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                 ") is not inside any aisle");
      }
      if (!spec.waypoints.empty()) {
        if ((p - spec.waypoints.back()).norm() < 1e-3) {
          fail(path, step, key, "repeats the previous waypoint");
        }
        spec.cruise_mps.push_back(cruise);
      }
      spec.waypoints.push_back(p);
      continue;
    }
    if (!step.IsMap() || step.size() != 1) {
      fail(path, step, key,
           "expected [x, y] or one of {stop: s}, {speed: m/s}, {reverse_park: id}");
    }
    const std::string kind = step.begin()->first.Scalar();
    const YAML::Node& value = step.begin()->second;
    if (spec.waypoints.empty()) {
      fail(path, step, key + "." + kind, "must follow a waypoint");
    }
    if (kind == "stop") {
      const double d = number(path, value, key + ".stop");
      if (d <= 0.0) {
        fail(path, value, key + ".stop", "duration must be > 0 s");
      }
      spec.stops.emplace_back(static_cast<int>(spec.waypoints.size()) - 1, d);
    } else if (kind == "speed") {
      cruise = number(path, value, key + ".speed");
      if (cruise < params.min_speed_mps || cruise > params.max_speed_mps) {
        fail(path, value, key + ".speed", "must be in [min_speed_mps, max_speed_mps]");
      }
    } else if (kind == "reverse_park") {
      const double id = number(path, value, key + ".reverse_park");
      const int slot = static_cast<int>(id);
      if (slot != id || slot < 0 || slot >= static_cast<int>(world.slots.size())) {
        fail(path, value, key + ".reverse_park",
             "no slot " + value.Scalar() + " (the world has " + std::to_string(world.slots.size()) +
                 ")");
      }
      if (world.slots[slot].occupied) {
        fail(path, value, key + ".reverse_park", "slot " + value.Scalar() + " is occupied");
      }
      if (spec.waypoints.size() < 2) {
        fail(path, value, key + ".reverse_park", "needs two waypoints before it");
      }
      const ReversePark rp =
          plan_reverse_park(world.slots[slot], spec.waypoints[spec.waypoints.size() - 2],
                            spec.waypoints.back(), params);
      if (!rp.ok) {
        fail(path, value, key + ".reverse_park", rp.why);
      }
      spec.park_slot = slot;
    } else {
      fail(path, step, key + "." + kind, "unknown manoeuvre (expected stop, speed, reverse_park)");
    }
  }
  if (spec.waypoints.size() < 2) {
    fail(path, steps, "steps", "need at least 2 waypoints");
  }
  return spec;
}

}  // namespace avm::sim
