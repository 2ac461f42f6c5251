// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/path_geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace avm::sim {
namespace {

// A linear curvature ramp: κ goes from k0 to k1 over `length`.
struct CurvaturePiece {
  double length = 0.0;
  double k0 = 0.0;
  double k1 = 0.0;
};

std::vector<CurvaturePiece> corner_pieces(const CornerShape& c) {
  std::vector<CurvaturePiece> pieces;
  pieces.push_back({c.clothoid_length, 0.0, c.kappa_peak});
  if (c.arc_length > 0.0) {
    pieces.push_back({c.arc_length, c.kappa_peak, c.kappa_peak});
  }
  pieces.push_back({c.clothoid_length, c.kappa_peak, 0.0});
  return pieces;
}

// Integrates pieces from pose (x, y, theta) with steps ≤ ds; appends samples after the first
// if `out` is given. Headings are exact (κ is linear); positions use Simpson's rule per step.
void integrate(const std::vector<CurvaturePiece>& pieces, double ds, double& s, double& x,
               double& y, double& theta, std::vector<PathSample>* out) {
  for (const CurvaturePiece& p : pieces) {
    const int steps = std::max(1, static_cast<int>(std::ceil(p.length / ds - 1e-9)));
    const double h = p.length / steps;
    const double dk = (p.k1 - p.k0) / p.length;
    for (int i = 0; i < steps; ++i) {
      const double u0 = i * h;
      auto heading = [&](double u) {
        return theta + p.k0 * (u - u0) + 0.5 * dk * (u * u - u0 * u0);
      };
      const double tm = heading(u0 + 0.5 * h);
      const double t1 = heading(u0 + h);
      x += h / 6.0 * (std::cos(theta) + 4.0 * std::cos(tm) + std::cos(t1));
      y += h / 6.0 * (std::sin(theta) + 4.0 * std::sin(tm) + std::sin(t1));
      theta = t1;
      s += h;
      if (out != nullptr) {
        out->push_back({s, x, y, theta, p.k0 + dk * (u0 + h)});
      }
    }
  }
}

}  // namespace

CornerShape corner_shape(double turn, double radius_m, double clothoid_length_m) {
  CornerShape c;
  c.turn = turn;
  const double a = std::abs(turn);
  if (a < 1e-9) {
    return c;
  }
  const double sign = turn > 0.0 ? 1.0 : -1.0;
  const double k_max = 1.0 / radius_m;
  c.clothoid_length = clothoid_length_m;
  if (a >= k_max * clothoid_length_m) {
    c.kappa_peak = sign * k_max;
    c.arc_length = (a - k_max * clothoid_length_m) / k_max;
  } else {
    c.kappa_peak = sign * a / clothoid_length_m;
  }
  // End point of the corner in its local frame (start at origin, heading 0).
  double s = 0.0, x = 0.0, y = 0.0, theta = 0.0;
  integrate(corner_pieces(c), 0.002, s, x, y, theta, nullptr);
  // Vertex: where the outgoing line through (x, y) along `turn` meets the x axis.
  c.tangent_length = x - y * std::cos(turn) / std::sin(turn);
  return c;
}

SmoothPath smooth_polyline(const std::vector<Eigen::Vector2d>& waypoints, double radius_m,
                           double clothoid_length_m, double ds) {
  const size_t n = waypoints.size();
  if (n < 2) {
    throw std::invalid_argument("route: need at least 2 waypoints");
  }
  std::vector<double> seg_len(n - 1), seg_dir(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d d = waypoints[i + 1] - waypoints[i];
    seg_len[i] = d.norm();
    if (seg_len[i] < 1e-6) {
      throw std::invalid_argument("route: waypoint " + std::to_string(i + 1) +
                                  " repeats the previous one");
    }
    seg_dir[i] = std::atan2(d.y(), d.x());
  }
  std::vector<CornerShape> corners(n);
  for (size_t i = 1; i + 1 < n; ++i) {
    const double turn = std::remainder(seg_dir[i] - seg_dir[i - 1], 2.0 * M_PI);
    if (std::abs(turn) > M_PI - 0.05) {
      throw std::invalid_argument("route: waypoint " + std::to_string(i) + " makes a U-turn");
    }
    corners[i] = corner_shape(turn, radius_m, clothoid_length_m);
  }
  for (size_t i = 0; i + 1 < n; ++i) {
    if (corners[i].tangent_length + corners[i + 1].tangent_length > seg_len[i] + 1e-9) {
      throw std::invalid_argument("route: segment from waypoint " + std::to_string(i) + " to " +
                                  std::to_string(i + 1) + " (" + std::to_string(seg_len[i]) +
                                  " m) is too short for its turns");
    }
  }
  SmoothPath path;
  path.ds = ds;
  path.waypoint_s.assign(n, 0.0);
  path.waypoint_mid_s.assign(n, 0.0);
  double s = 0.0, x = waypoints[0].x(), y = waypoints[0].y(), theta = seg_dir[0];
  path.samples.push_back({0.0, x, y, theta, 0.0});
  for (size_t i = 0; i + 1 < n; ++i) {
    const double straight = seg_len[i] - corners[i].tangent_length - corners[i + 1].tangent_length;
    if (straight > 1e-9) {
      integrate({{straight, 0.0, 0.0}}, ds, s, x, y, theta, &path.samples);
    }
    path.waypoint_s[i + 1] = s;
    path.waypoint_mid_s[i + 1] = s + 0.5 * corners[i + 1].length();
    if (i + 2 < n && std::abs(corners[i + 1].turn) > 0.0) {
      integrate(corner_pieces(corners[i + 1]), ds, s, x, y, theta, &path.samples);
    }
  }
  path.length = s;
  path.waypoint_s[n - 1] = s;
  path.waypoint_mid_s[n - 1] = s;
  return path;
}

PathSample path_at(const SmoothPath& path, double s) {
  const std::vector<PathSample>& v = path.samples;
  if (s <= 0.0) {
    return v.front();
  }
  if (s >= path.length) {
    return v.back();
  }
  // Samples are nearly uniform: guess, then correct.
  size_t i = std::min(v.size() - 2, static_cast<size_t>(s / path.ds));
  while (i > 0 && v[i].s > s) {
    --i;
  }
  while (i + 2 < v.size() && v[i + 1].s < s) {
    ++i;
  }
  const double u = (s - v[i].s) / (v[i + 1].s - v[i].s);
  PathSample r;
  r.s = s;
  r.x = v[i].x + u * (v[i + 1].x - v[i].x);
  r.y = v[i].y + u * (v[i + 1].y - v[i].y);
  r.theta = v[i].theta + u * (v[i + 1].theta - v[i].theta);
  r.kappa = v[i].kappa + u * (v[i + 1].kappa - v[i].kappa);
  return r;
}

}  // namespace avm::sim
