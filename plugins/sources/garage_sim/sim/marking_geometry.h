// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Small polygon helpers shared by the world generator's marking painters: rectangles, the
// signed area, orientation fixing and rigid placement of polygons built in a local frame.
// Header-only, pure functions on Polygon (world.h); thread-safe.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_MARKING_GEOMETRY_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_MARKING_GEOMETRY_H_

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim {

// The signed area [m²], > 0 for counter-clockwise polygons.
inline double signed_area(const Polygon& polygon) {
  double twice = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

// Reverses a clockwise polygon in place so that it is counter-clockwise.
inline void make_ccw(Polygon* polygon) {
  if (signed_area(*polygon) < 0.0) {
    std::reverse(polygon->begin(), polygon->end());
  }
}

// The axis-aligned rectangle [x0, x1] × [y0, y1] (any order of the bounds), counter-clockwise.
inline Polygon rectangle(double x0, double x1, double y0, double y1) {
  const double lo_x = std::min(x0, x1), hi_x = std::max(x0, x1);
  const double lo_y = std::min(y0, y1), hi_y = std::max(y0, y1);
  return {{lo_x, lo_y}, {hi_x, lo_y}, {hi_x, hi_y}, {lo_x, hi_y}};
}

// A 2-D rigid placement: p_to = origin + R(yaw) p_from.
struct Placement2d {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double yaw = 0.0;
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return origin + Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y());
  }
  Polygon apply(const Polygon& polygon) const {
    Polygon out;
    out.reserve(polygon.size());
    for (const Eigen::Vector2d& p : polygon) {
      out.push_back(apply(p));
    }
    return out;
  }
};

// The polygon mirrored across the x axis (y → −y), kept counter-clockwise.
inline Polygon mirror_y(const Polygon& polygon) {
  Polygon out;
  out.reserve(polygon.size());
  for (auto it = polygon.rbegin(); it != polygon.rend(); ++it) {
    out.emplace_back(it->x(), -it->y());
  }
  return out;
}

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_MARKING_GEOMETRY_H_
