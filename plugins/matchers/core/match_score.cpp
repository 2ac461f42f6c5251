// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/matchers/core/match_score.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plugins/matchers/core/icp_options.h"

namespace avm::matchers {
namespace {

// Cell indices packed into one key (unsigned: shifting a negative index is undefined).
uint64_t cell_key(int64_t ix, int64_t iy) {
  return (static_cast<uint64_t>(ix) << 32) ^ (static_cast<uint64_t>(iy) & 0xffffffffULL);
}

// Clamped to 32 bits (the key's halves); far points then share an edge cell, and the exact
// distance test still decides.
int64_t cell_index(double v, double cell) {
  return static_cast<int64_t>(std::clamp(std::floor(v / cell), -2147483648.0, 2147483647.0));
}

}  // namespace

void MatchScorer::Grid::build(const std::vector<float>& xy, double cell_size) {
  cell = cell_size;
  entries.clear();
  for (size_t i = 0; i < xy.size() / 2; ++i) {
    entries.emplace_back(cell_key(cell_index(xy[2 * i], cell), cell_index(xy[2 * i + 1], cell)),
                         static_cast<uint32_t>(i));
  }
  std::sort(entries.begin(), entries.end());
}

bool MatchScorer::Grid::any_within(const std::vector<float>& xy,
                                   const std::vector<uint8_t>& classes, double x, double y,
                                   double radius, int class_id) const {
  const int64_t ix = cell_index(x, cell);
  const int64_t iy = cell_index(y, cell);
  const double r2 = radius * radius;
  for (int64_t dx = -1; dx <= 1; ++dx) {
    for (int64_t dy = -1; dy <= 1; ++dy) {
      const uint64_t key = cell_key(ix + dx, iy + dy);
      auto it = std::lower_bound(entries.begin(), entries.end(), std::make_pair(key, uint32_t{0}));
      for (; it != entries.end() && it->first == key; ++it) {
        const size_t i = it->second;
        if (class_id >= 0 && classes[i] != class_id) {
          continue;
        }
        const double ex = xy[2 * i] - x;
        const double ey = xy[2 * i + 1] - y;
        if (ex * ex + ey * ey <= r2) {
          return true;
        }
      }
    }
  }
  return false;
}

ScoreResult MatchScorer::score(const SemanticTarget& target, const avm_point* source, size_t count,
                               const Pose2& T_target_source, double overlap_radius_m,
                               const std::array<double, 256>& class_weights) {
  xy_.clear();
  classes_.clear();
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  const Eigen::Matrix2d R = T_target_source.rotation();
  const Eigen::Vector2d t = T_target_source.translation();
  for (size_t i = 0; i < count; ++i) {
    const avm_point& s = source[i];
    if (s.class_id == kBackgroundClass || s.class_id == kIgnoreClass) {
      continue;
    }
    const Eigen::Vector2d p = R * Eigen::Vector2d(s.x, s.y) + t;
    xy_.push_back(static_cast<float>(p.x()));
    xy_.push_back(static_cast<float>(p.y()));
    classes_.push_back(s.class_id);
    min_x = std::min(min_x, p.x());
    max_x = std::max(max_x, p.x());
    min_y = std::min(min_y, p.y());
    max_y = std::max(max_y, p.y());
  }
  ScoreResult out;
  if (classes_.empty()) {
    return out;
  }
  footprint_.build(xy_, overlap_radius_m);
  match_.build(xy_, kScoreMatchDistance);
  double in_footprint = 0.0;
  double matched = 0.0;
  for (const auto& cloud : target.clouds()) {
    const double w = class_weights[cloud->class_id()];
    if (!(w > 0.0)) {
      continue;
    }
    for (size_t j = 0; j < cloud->size(); ++j) {
      const double x = cloud->x(j);
      const double y = cloud->y(j);
      if (x < min_x - overlap_radius_m || x > max_x + overlap_radius_m ||
          y < min_y - overlap_radius_m || y > max_y + overlap_radius_m) {
        continue;
      }
      if (!footprint_.any_within(xy_, classes_, x, y, overlap_radius_m, -1)) {
        continue;
      }
      ++out.overlap_points;
      in_footprint += w;
      if (match_.any_within(xy_, classes_, x, y, kScoreMatchDistance, cloud->class_id())) {
        matched += w;
      }
    }
  }
  out.score = in_footprint > 0.0 ? matched / in_footprint : 0.0;
  return out;
}

}  // namespace avm::matchers
