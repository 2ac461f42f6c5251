// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/arrow_shapes.h"

#include <algorithm>
#include <limits>

#include "plugins/sources/garage_sim/sim/marking_geometry.h"

namespace avm::sim {
namespace {

constexpr double kShaftHalf = 0.15;  // [m] a
constexpr double kHeadHalf = 0.45;   // [m] h
constexpr double kHeadLength = 1.1;  // [m]

// Straight: shaft from x = 0, head ending at x = length.
ArrowPolygon straight(double length) {
  const double a = kShaftHalf, h = kHeadHalf, xs = length - kHeadLength;
  return {{{0, -a}, {xs, -a}, {xs, -h}, {length, 0}, {xs, h}, {xs, a}, {0, a}}, 3};
}

// Left turn: shaft up to x = bend, an arm to the left with its head pointing +y.
ArrowPolygon left(double length) {
  const double a = kShaftHalf, h = kHeadHalf, x = length - h, y = 1.0;
  return {{{0, -a},
           {x + a, -a},
           {x + a, y},
           {x + h, y},
           {x, y + kHeadLength},
           {x - h, y},
           {x - a, y},
           {x - a, a},
           {0, a}},
          4};
}

// Straight with a left branch leaving the shaft at x = branch.
ArrowPolygon straight_left(double length) {
  const double a = kShaftHalf, h = kHeadHalf, xs = length - kHeadLength;
  const double xb = 0.45 * length, y = 0.9;
  return {{{0, -a},
           {xs, -a},
           {xs, -h},
           {length, 0},
           {xs, h},
           {xs, a},
           {xb + a, a},
           {xb + a, y},
           {xb + h, y},
           {xb, y + kHeadLength},
           {xb - h, y},
           {xb - a, y},
           {xb - a, a},
           {0, a}},
          3};
}

// U-turn to the left: up the right leg, across, back down the left leg to a head at the rear.
ArrowPolygon u_turn(double length) {
  const double a = kShaftHalf, h = kHeadHalf, d = 1.3;
  const double x = length - a, xh = 0.5 * length + kHeadLength / 2;
  return {{{0, -a},
           {x + a, -a},
           {x + a, d + a},
           {xh, d + a},
           {xh, d + h},
           {xh - kHeadLength, d},
           {xh, d - h},
           {xh, d - a},
           {x - a, d - a},
           {x - a, a},
           {0, a}},
          5};
}

ArrowPolygon mirrored(const ArrowPolygon& arrow) {
  const int n = static_cast<int>(arrow.polygon.size());
  return {mirror_y(arrow.polygon), n - 1 - arrow.tip_index};
}

}  // namespace

const char* arrow_kind(ArrowShape shape) {
  switch (shape) {
    case ArrowShape::kStraight:
      return "arrow_straight";
    case ArrowShape::kLeft:
      return "arrow_left";
    case ArrowShape::kRight:
      return "arrow_right";
    case ArrowShape::kStraightLeft:
      return "arrow_straight_left";
    case ArrowShape::kStraightRight:
      return "arrow_straight_right";
    case ArrowShape::kUTurn:
      return "arrow_u_turn";
  }
  return "arrow";
}

ArrowPolygon arrow_polygon(ArrowShape shape, double length_m) {
  ArrowPolygon arrow;
  switch (shape) {
    case ArrowShape::kStraight:
      arrow = straight(length_m);
      break;
    case ArrowShape::kLeft:
      arrow = left(length_m);
      break;
    case ArrowShape::kRight:
      arrow = mirrored(left(length_m));
      break;
    case ArrowShape::kStraightLeft:
      arrow = straight_left(length_m);
      break;
    case ArrowShape::kStraightRight:
      arrow = mirrored(straight_left(length_m));
      break;
    case ArrowShape::kUTurn:
      arrow = u_turn(length_m);
      break;
  }
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector2d hi = -lo;
  for (const Eigen::Vector2d& p : arrow.polygon) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector2d centre = 0.5 * (lo + hi);
  for (Eigen::Vector2d& p : arrow.polygon) {
    p -= centre;
  }
  return arrow;
}

}  // namespace avm::sim
