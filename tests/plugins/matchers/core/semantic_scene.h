// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Synthetic semantic scenes for the matcher tests and benchmark: painted strokes (segments of a
// class and width) in a world frame, sampled into avm_point clouds.
//   sample(): each stroke gets ⌈length · points_per_m⌉ points, uniform along it and across its
//   width (width 0: on the centre line), plus isotropic Gaussian noise σ on x and y [m].
//   frame(): a BEV frame seen from T_world_base: the points of an independent sampling inside
//   the BEV window (x forward ±8.59 m, y left ±7.125 m: the paper's 17.18 × 14.25 m BEV) and
//   outside the ego vehicle (x in [-1.2, 4.0], |y| ≤ 1.0), in base_link, plus outliers uniform
//   in the window with random classes 1..5.
// Random numbers are counter-based (SplitMix64 of (seed, stream, index)), so a scene is a pure
// function of its seed (DESIGN.md §5).
#ifndef AVM_TESTS_PLUGINS_MATCHERS_CORE_SEMANTIC_SCENE_H_
#define AVM_TESTS_PLUGINS_MATCHERS_CORE_SEMANTIC_SCENE_H_

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "avm/sdk/abi.h"
#include "plugins/matchers/core/planar_pose.h"

namespace avm::matchers::testing {

inline uint64_t mix(uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class Rng {
 public:
  Rng(uint64_t seed, uint64_t stream) : key_(mix(mix(seed) ^ stream)) {}
  double uniform(uint64_t i, uint64_t lane = 0) const {  // (0, 1)
    return (static_cast<double>(mix(mix(key_ ^ i) ^ lane) >> 11) + 0.5) * 0x1.0p-53;
  }
  double uniform(double lo, double hi, uint64_t i, uint64_t lane = 0) const {
    return lo + (hi - lo) * uniform(i, lane);
  }
  double normal(uint64_t i, uint64_t lane = 0) const {
    const double u1 = uniform(i, 2 * lane + 100);
    const double u2 = uniform(i, 2 * lane + 101);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  uint64_t key_;
};

struct Stroke {
  uint8_t class_id;
  Eigen::Vector2d a;
  Eigen::Vector2d b;
  double width;  // [m]; 0: a thin line
};

struct Sampling {
  double points_per_m = 30.0;
  double noise_m = 0.02;
};

inline avm_point make_point(double x, double y, uint8_t class_id) {
  avm_point p{};
  p.x = static_cast<float>(x);
  p.y = static_cast<float>(y);
  p.weight = 1.0f;
  p.class_id = class_id;
  return p;
}

// All strokes sampled in the world frame.
inline std::vector<avm_point> sample(const std::vector<Stroke>& strokes, const Sampling& s,
                                     uint64_t seed, uint64_t stream) {
  const Rng rng(seed, stream);
  std::vector<avm_point> out;
  uint64_t k = 0;
  for (const Stroke& stroke : strokes) {
    const Eigen::Vector2d d = stroke.b - stroke.a;
    const double length = d.norm();
    const Eigen::Vector2d across = Eigen::Vector2d(-d.y(), d.x()) / length;
    const int n = static_cast<int>(std::ceil(length * s.points_per_m));
    for (int i = 0; i < n; ++i, ++k) {
      const Eigen::Vector2d p = stroke.a + rng.uniform(k, 0) * d +
                                (rng.uniform(k, 1) - 0.5) * stroke.width * across +
                                s.noise_m * Eigen::Vector2d(rng.normal(k, 0), rng.normal(k, 1));
      out.push_back(make_point(p.x(), p.y(), stroke.class_id));
    }
  }
  return out;
}

inline bool in_bev_window(const Eigen::Vector2d& p_base) {
  const bool in_window = std::fabs(p_base.x()) <= 8.59 && std::fabs(p_base.y()) <= 7.125;
  const bool on_ego = p_base.x() >= -1.2 && p_base.x() <= 4.0 && std::fabs(p_base.y()) <= 1.0;
  return in_window && !on_ego;
}

// A BEV frame's points in base_link, seen from T_world_base; outliers as a fraction of the
// inliers.
inline std::vector<avm_point> frame(const std::vector<Stroke>& strokes, const Sampling& s,
                                    const Pose2& T_world_base, uint64_t seed,
                                    double outlier_fraction = 0.0) {
  const Pose2 T_base_world = T_world_base.inverse();
  std::vector<avm_point> out;
  for (const avm_point& p : sample(strokes, s, seed, 1)) {
    const Eigen::Vector2d q = T_base_world.apply(Eigen::Vector2d(p.x, p.y));
    if (in_bev_window(q)) {
      out.push_back(make_point(q.x(), q.y(), p.class_id));
    }
  }
  const Rng rng(seed, 2);
  const int outliers = static_cast<int>(outlier_fraction * static_cast<double>(out.size()));
  for (int i = 0; i < outliers; ++i) {
    const Eigen::Vector2d q(rng.uniform(-8.59, 8.59, i, 0), rng.uniform(-7.125, 7.125, i, 1));
    if (in_bev_window(q)) {
      out.push_back(make_point(q.x(), q.y(), static_cast<uint8_t>(1 + (mix(i ^ seed) % 5))));
    }
  }
  return out;
}

// A garage aisle: lane lines (class 1) along x at y = ±3, slot separators every 2.5 m and slot
// back lines (class 2), two arrows (class 4) pointing opposite ways, a stop line (class 5).
inline std::vector<Stroke> garage_scene(double half_length_m = 20.0, double width_scale = 1.0) {
  const double L = half_length_m;
  const double lw = 0.15 * width_scale;
  std::vector<Stroke> s;
  for (double side : {-1.0, 1.0}) {
    s.push_back({1, {-L, 3.0 * side}, {L, 3.0 * side}, lw});
    s.push_back({2, {-L, 8.3 * side}, {L, 8.3 * side}, 0.12 * width_scale});
    for (double x = -L; x <= L + 1e-9; x += 2.5) {
      s.push_back({2, {x, 3.3 * side}, {x, 8.3 * side}, 0.12 * width_scale});
    }
  }
  // Arrows: shaft and a triangular head, one at x = -5 pointing +x, one at x = 6 pointing -x.
  for (double dir : {1.0, -1.0}) {
    const double x0 = dir > 0 ? -7.0 : 8.0;
    const double y0 = dir > 0 ? -1.2 : 1.2;
    const Eigen::Vector2d tail(x0, y0), neck(x0 + 3.0 * dir, y0), tip(x0 + 4.2 * dir, y0);
    const Eigen::Vector2d wl(neck.x(), y0 + 0.6), wr(neck.x(), y0 - 0.6);
    s.push_back({4, tail, neck, 0.3 * width_scale});
    s.push_back({4, wl, tip, lw});
    s.push_back({4, wr, tip, lw});
    s.push_back({4, wl, wr, lw});
  }
  s.push_back({5, {12.0, -2.5}, {12.0, 2.5}, 0.4 * width_scale});
  return s;
}

// A corridor of parallel lines only, along x: classes 1, 2, 1 at y = -2.5, 0, 2.5.
inline std::vector<Stroke> corridor_scene(double half_length_m = 40.0) {
  return {{1, {-half_length_m, -2.5}, {half_length_m, -2.5}, 0.15},
          {2, {-half_length_m, 0.0}, {half_length_m, 0.0}, 0.15},
          {1, {-half_length_m, 2.5}, {half_length_m, 2.5}, 0.15}};
}

}  // namespace avm::matchers::testing

#endif  // AVM_TESTS_PLUGINS_MATCHERS_CORE_SEMANTIC_SCENE_H_
