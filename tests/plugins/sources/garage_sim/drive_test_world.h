// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// A small hand-made garage for the drive and motion-sensor tests (independent of the world
// generator): 100 × 44 m, two slot-lined aisles along x (y = 10 and y = 34, 6 m wide, slots
// 2.5 × 5.3 m on both sides, half of them occupied by parked-car boxes), three connector
// aisles along y (x = 10, 50, 90), pillars beside the slot rows, and the road graph along the
// centrelines (6 nodes, 7 edges). Also helpers to test that a pose is on the drivable floor.
#ifndef AVM_TESTS_PLUGINS_SOURCES_GARAGE_SIM_DRIVE_TEST_WORLD_H_
#define AVM_TESTS_PLUGINS_SOURCES_GARAGE_SIM_DRIVE_TEST_WORLD_H_

#include <algorithm>
#include <cmath>

#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim::testing {

inline void add_slot_row(World& w, int aisle, double y_entry, double depth_sign, double x0,
                         double x1) {
  for (double x = x0; x + 2.5 <= x1 + 1e-9; x += 2.5) {
    Slot s;
    s.id = static_cast<int>(w.slots.size());
    s.aisle = aisle;
    const double yb = y_entry + depth_sign * 5.3;
    if (depth_sign > 0) {
      s.corners = {Eigen::Vector2d(x, y_entry), Eigen::Vector2d(x + 2.5, y_entry),
                   Eigen::Vector2d(x + 2.5, yb), Eigen::Vector2d(x, yb)};
    } else {
      s.corners = {Eigen::Vector2d(x + 2.5, y_entry), Eigen::Vector2d(x, y_entry),
                   Eigen::Vector2d(x, yb), Eigen::Vector2d(x + 2.5, yb)};
    }
    s.occupied = (s.id % 4 == 1 || s.id % 4 == 2);
    if (s.occupied) {
      Box car;
      car.kind = Box::Kind::kParkedCar;
      car.centre = Eigen::Vector2d(x + 1.25, y_entry + depth_sign * 2.65);
      car.yaw = M_PI / 2;
      car.half_size = Eigen::Vector2d(2.3, 0.9);
      car.height = 1.5;
      w.boxes.push_back(car);
    }
    w.slots.push_back(s);
  }
}

inline World make_drive_test_world() {
  World w;
  w.seed = 1;
  w.length_m = 100.0;
  w.width_m = 44.0;
  auto aisle = [&](Eigen::Vector2d a, Eigen::Vector2d b, bool connector) {
    Aisle x;
    x.id = static_cast<int>(w.aisles.size());
    x.start = a;
    x.end = b;
    x.width = 6.0;
    x.connector = connector;
    w.aisles.push_back(x);
  };
  aisle({10, 10}, {90, 10}, false);
  aisle({10, 34}, {90, 34}, false);
  aisle({10, 10}, {10, 34}, true);
  aisle({50, 10}, {50, 34}, true);
  aisle({90, 10}, {90, 34}, true);
  for (int a = 0; a < 2; ++a) {
    const double y = a == 0 ? 10.0 : 34.0;
    for (double x0 : {14.0, 54.0}) {
      add_slot_row(w, a, y + 3.0, 1.0, x0, x0 + 32.0);
      add_slot_row(w, a, y - 3.0, -1.0, x0, x0 + 32.0);
    }
  }
  for (double x : {13.6, 46.5, 53.5, 86.4}) {
    Box p;
    p.kind = Box::Kind::kPillar;
    p.centre = Eigen::Vector2d(x, 22.0);
    p.half_size = Eigen::Vector2d(0.3, 0.3);
    p.height = 2.8;
    w.boxes.push_back(p);
  }
  w.roads.nodes = {{10, 10}, {50, 10}, {90, 10}, {10, 34}, {50, 34}, {90, 34}};
  w.roads.edges = {{0, 1}, {1, 2}, {3, 4}, {4, 5}, {0, 3}, {1, 4}, {2, 5}};
  return w;
}

// Inside some aisle's rectangle (centreline ± width/2, ends extended by width/2) shrunk by
// `margin`.
inline bool in_aisles(const World& w, const Eigen::Vector2d& p, double margin) {
  for (const Aisle& a : w.aisles) {
    const Eigen::Vector2d u = (a.end - a.start).normalized();
    const double along = (p - a.start).dot(u);
    const double across = std::abs(u.x() * (p - a.start).y() - u.y() * (p - a.start).x());
    const double half = 0.5 * a.width - margin;
    if (along >= -half && along <= (a.end - a.start).norm() + half && across <= half) {
      return true;
    }
  }
  return false;
}

inline bool in_slot(const Slot& s, const Eigen::Vector2d& p) {
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d e = s.corners[(i + 1) % 4] - s.corners[i];
    const Eigen::Vector2d q = p - s.corners[i];
    if (e.x() * q.y() - e.y() * q.x() < 0.0) {
      return false;
    }
  }
  return true;
}

// Distance from p to a box's rectangle (0 inside).
inline double distance_to_box(const Box& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d q = Eigen::Rotation2Dd(-b.yaw) * (p - b.centre);
  const double dx = std::max(0.0, std::abs(q.x()) - b.half_size.x());
  const double dy = std::max(0.0, std::abs(q.y()) - b.half_size.y());
  return std::hypot(dx, dy);
}

}  // namespace avm::sim::testing

#endif  // AVM_TESTS_PLUGINS_SOURCES_GARAGE_SIM_DRIVE_TEST_WORLD_H_
