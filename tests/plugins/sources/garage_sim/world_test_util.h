// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Geometry checks shared by the world generator's tests: point in polygon, polygon
// simplicity, box corners. Test-only; header-only.
#ifndef AVM_TESTS_PLUGINS_SOURCES_GARAGE_SIM_WORLD_TEST_UTIL_H_
#define AVM_TESTS_PLUGINS_SOURCES_GARAGE_SIM_WORLD_TEST_UTIL_H_

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim::test {

// Even-odd rule; points on the boundary count as inside within `tol` [m].
inline double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                  const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(1e-18, ab.squaredNorm()), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

inline bool inside(const Polygon& poly, const Eigen::Vector2d& p, double tol = 1e-6) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if (distance_to_segment(p, poly[j], poly[i]) <= tol) {
      return true;
    }
    if ((poly[i].y() > p.y()) != (poly[j].y() > p.y()) &&
        p.x() < (poly[j].x() - poly[i].x()) * (p.y() - poly[i].y()) / (poly[j].y() - poly[i].y()) +
                    poly[i].x()) {
      in = !in;
    }
  }
  return in;
}

inline double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Proper crossing of segments ab and cd (touching ends do not count).
inline bool segments_cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                           const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 1e-12 && d2 < -1e-12) || (d1 < -1e-12 && d2 > 1e-12)) &&
         ((d3 > 1e-12 && d4 < -1e-12) || (d3 < -1e-12 && d4 > 1e-12));
}

// No two non-adjacent edges cross.
inline bool is_simple(const Polygon& poly) {
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) {
        continue;
      }
      if (segments_cross(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n])) {
        return false;
      }
    }
  }
  return true;
}

inline std::array<Eigen::Vector2d, 4> box_corners(const Box& box) {
  const Eigen::Vector2d ax(std::cos(box.yaw), std::sin(box.yaw));
  const Eigen::Vector2d ay(-ax.y(), ax.x());
  const Eigen::Vector2d u = box.half_size.x() * ax, v = box.half_size.y() * ay;
  return {box.centre - u - v, box.centre + u - v, box.centre + u + v, box.centre - u + v};
}

// Distance from p to the box's footprint (0 inside).
inline double distance_to_box(const Box& box, const Eigen::Vector2d& p) {
  const Eigen::Vector2d ax(std::cos(box.yaw), std::sin(box.yaw));
  const Eigen::Vector2d d = p - box.centre;
  const Eigen::Vector2d local(d.dot(ax), -d.x() * ax.y() + d.y() * ax.x());
  const Eigen::Vector2d excess = (local.cwiseAbs() - box.half_size).cwiseMax(0.0);
  return excess.norm();
}

}  // namespace avm::sim::test

#endif  // AVM_TESTS_PLUGINS_SOURCES_GARAGE_SIM_WORLD_TEST_UTIL_H_
