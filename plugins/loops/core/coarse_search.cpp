// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/loops/core/coarse_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace avm::loops {
namespace {

constexpr int kLutSize = 1024;  // exp(−d²/2σ²) sampled over d² ∈ [0, 9σ²]

bool scored_class(uint8_t c) { return c != 0 && c != 255; }

}  // namespace

int coarse_levels(double window_m, double resolution_m) {
  const int w = static_cast<int>(std::ceil(window_m / resolution_m - 1e-9));
  int h = 0;
  while ((1 << h) < 2 * w + 1) {
    ++h;
  }
  return h + 1;
}

CoarseGrid::CoarseGrid(const avm_point* points, size_t count, double resolution_m, double sigma_m,
                       int levels)
    : resolution_m_(resolution_m), levels_(levels) {
  slot_of_.fill(-1);
  const double reach = 3.0 * sigma_m;
  Eigen::Vector2d lo(std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  Eigen::Vector2d hi = -lo;
  int slots = 0;
  for (size_t i = 0; i < count; ++i) {
    if (!scored_class(points[i].class_id)) {
      continue;
    }
    const Eigen::Vector2d p(points[i].x, points[i].y);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    if (slot_of_[points[i].class_id] < 0) {
      slot_of_[points[i].class_id] = static_cast<int16_t>(slots++);
    }
  }
  pad_ = (1 << (levels_ - 1)) - 1;
  if (slots == 0) {
    stride_ = pad_;
    return;
  }
  origin_ = lo - Eigen::Vector2d::Constant(reach);
  width_ = static_cast<int>(std::ceil((hi.x() - lo.x() + 2.0 * reach) / resolution_m)) + 1;
  height_ = static_cast<int>(std::ceil((hi.y() - lo.y() + 2.0 * reach) / resolution_m)) + 1;
  stride_ = width_ + pad_;
  const size_t cells = static_cast<size_t>(stride_) * static_cast<size_t>(height_ + pad_);
  data_.assign(static_cast<size_t>(slots) * static_cast<size_t>(levels_),
               std::vector<uint8_t>(cells, 0));

  std::array<uint8_t, kLutSize + 1> lut{};
  const double d2_max = reach * reach;
  for (int k = 0; k <= kLutSize; ++k) {
    const double d2 = d2_max * k / kLutSize;
    lut[k] = static_cast<uint8_t>(std::lround(255.0 * std::exp(-d2 / (2.0 * sigma_m * sigma_m))));
  }
  const int span = static_cast<int>(std::ceil(reach / resolution_m));
  for (size_t i = 0; i < count; ++i) {
    if (!scored_class(points[i].class_id)) {
      continue;
    }
    uint8_t* l0 = data_[index(slot_of_[points[i].class_id], 0)].data();
    const double px = (points[i].x - origin_.x()) / resolution_m - 0.5;  // in cell-centre units
    const double py = (points[i].y - origin_.y()) / resolution_m - 0.5;
    const int cx = static_cast<int>(std::lround(px));
    const int cy = static_cast<int>(std::lround(py));
    for (int y = std::max(0, cy - span); y <= std::min(height_ - 1, cy + span); ++y) {
      const double dy = (y - py) * resolution_m;
      uint8_t* row = l0 + static_cast<size_t>(y + pad_) * stride_ + pad_;
      for (int x = std::max(0, cx - span); x <= std::min(width_ - 1, cx + span); ++x) {
        const double dx = (x - px) * resolution_m;
        const double d2 = dx * dx + dy * dy;
        if (d2 <= d2_max) {
          const uint8_t v = lut[static_cast<size_t>(std::lround(d2 / d2_max * kLutSize))];
          row[x] = std::max(row[x], v);
        }
      }
    }
  }
  // M^h(x, y) = max of M^{h-1} at (x, y), (x + s, y), (x, y + s), (x + s, y + s), s = 2^{h-1};
  // cells beyond the grid's high sides are 0.
  for (int s = 0; s < slots; ++s) {
    for (int h = 1; h < levels_; ++h) {
      const uint8_t* prev = data_[index(s, h - 1)].data();
      uint8_t* cur = data_[index(s, h)].data();
      const int step = 1 << (h - 1);
      const auto at = [&](int x, int y) -> uint8_t {  // padded coordinates
        return x < stride_ && y < height_ + pad_ ? prev[static_cast<size_t>(y) * stride_ + x] : 0;
      };
      for (int y = 0; y < height_ + pad_; ++y) {
        for (int x = 0; x < stride_; ++x) {
          cur[static_cast<size_t>(y) * stride_ + x] =
              std::max(std::max(at(x, y), at(x + step, y)),
                       std::max(at(x, y + step), at(x + step, y + step)));
        }
      }
    }
  }
}

size_t CoarseGrid::bytes() const {
  size_t n = 0;
  for (const auto& d : data_) {
    n += d.size();
  }
  return n;
}

double CoarseMatcher::bound(const CoarseGrid& grid, int angle, int i0, int j0, int level) {
  ++evaluated_;
  const int pad = grid.pad();
  const int x_end = grid.width();
  const int y_end = grid.height();
  const Extent& e = extent_[static_cast<size_t>(angle)];
  const bool x_inside = e.min_x + i0 >= -pad && e.max_x + i0 < x_end;
  const bool y_inside = e.min_y + j0 >= -pad && e.max_y + j0 < y_end;
  // A term's cell at this translation is at index base + offset of the level's data.
  const int64_t base = int64_t{j0 + pad} * grid.stride() + (i0 + pad);
  const size_t* begin = term_begin_.data() + static_cast<size_t>(angle) * slots_;
  const auto by_row = [](const Term& t, int32_t row) { return t.y < row; };
  int64_t sum = 0;
  for (size_t s = 0; s < slots_; ++s) {
    const uint8_t* m = grid.level(static_cast<int>(s), level);
    const Term* first = terms_.data() + begin[s];
    const Term* last = terms_.data() + begin[s + 1];
    if (!y_inside) {  // a slot's terms are sorted by row: keep the rows inside the grid
      first = std::lower_bound(first, last, -pad - j0, by_row);
      last = std::lower_bound(first, last, y_end - j0, by_row);
    }
    if (x_inside) {
      for (const Term* t = first; t != last; ++t) {
        sum += int64_t{t->weight} * m[base + t->offset];
      }
      continue;
    }
    for (const Term* t = first; t != last; ++t) {
      const int x = t->x + i0;
      if (x >= -pad && x < x_end) {
        sum += int64_t{t->weight} * m[base + t->offset];
      }
    }
  }
  return static_cast<double>(sum) / (255.0 * static_cast<double>(count_));
}

void CoarseMatcher::build_terms(const CoarseGrid& grid, const Pose2& guess, int angles,
                                int half_angles, double step) {
  const double r = grid.resolution_m();
  terms_.clear();
  term_begin_.assign(static_cast<size_t>(angles) * slots_ + 1, 0);
  extent_.assign(static_cast<size_t>(angles),
                 {std::numeric_limits<int32_t>::max(), std::numeric_limits<int32_t>::min(),
                  std::numeric_limits<int32_t>::max(), std::numeric_limits<int32_t>::min()});
  // A cell's key orders cells row-major (the grid's memory order): y, then x, both biased to
  // unsigned, so that sorting plain integers sorts the cells.
  const auto key = [](int32_t x, int32_t y) {
    return (uint64_t{static_cast<uint32_t>(y) ^ 0x80000000u} << 32) |
           (static_cast<uint32_t>(x) ^ 0x80000000u);
  };
  std::vector<uint64_t>& cells = cell_keys_;
  for (int a = 0; a < angles; ++a) {
    const double yaw = guess.yaw + (a - half_angles) * step;
    const double c = std::cos(yaw);
    const double s = std::sin(yaw);
    Extent& e = extent_[static_cast<size_t>(a)];
    for (size_t slot = 0; slot < slots_; ++slot) {
      term_begin_[static_cast<size_t>(a) * slots_ + slot] = terms_.size();
      cells.clear();
      for (int k = slot_begin_[slot]; k < slot_begin_[slot + 1]; ++k) {
        const Eigen::Vector2d& p = points_[static_cast<size_t>(k)];
        const double x = c * p.x() - s * p.y() + guess.x - grid.origin().x();
        const double y = s * p.x() + c * p.y() + guess.y - grid.origin().y();
        // Far outside any grid: clamp so that offsets cannot overflow (the cell stays outside).
        const auto cx = static_cast<int32_t>(std::clamp(std::floor(x / r), -1e8, 1e8));
        const auto cy = static_cast<int32_t>(std::clamp(std::floor(y / r), -1e8, 1e8));
        cells.push_back(key(cx, cy));
      }
      std::sort(cells.begin(), cells.end());
      for (size_t i = 0; i < cells.size();) {
        size_t j = i + 1;
        while (j < cells.size() && cells[j] == cells[i]) ++j;
        const auto cx = static_cast<int32_t>(static_cast<uint32_t>(cells[i]) ^ 0x80000000u);
        const auto cy = static_cast<int32_t>(static_cast<uint32_t>(cells[i] >> 32) ^ 0x80000000u);
        const Term t{cx, cy, int64_t{cy} * grid.stride() + cx, static_cast<int32_t>(j - i)};
        i = j;
        terms_.push_back(t);
        e = {std::min(e.min_x, t.x), std::max(e.max_x, t.x), std::min(e.min_y, t.y),
             std::max(e.max_y, t.y)};
      }
    }
  }
  term_begin_.back() = terms_.size();
}

bool CoarseMatcher::excluded(const Node& node) const {
  if (exclude_r2_ < 0.0) return false;
  // The node's farthest corner from the disc's centre.
  const int size = (1 << node.level) - 1;
  const double dx = std::max(std::abs(node.i0 - exclude_i_), std::abs(node.i0 + size - exclude_i_));
  const double dy = std::max(std::abs(node.j0 - exclude_j_), std::abs(node.j0 + size - exclude_j_));
  return dx * dx + dy * dy <= exclude_r2_;
}

void CoarseMatcher::branch(const CoarseGrid& grid, const Node& node) {
  if (excluded(node)) {
    return;
  }
  if (node.level == 0) {
    found_ = true;
    best_ = node;
    return;
  }
  const int step = 1 << (node.level - 1);
  std::array<Node, 4> children{};
  int n = 0;
  for (const int dj : {0, step}) {
    for (const int di : {0, step}) {
      const int i0 = node.i0 + di;
      const int j0 = node.j0 + dj;
      if (i0 > w_ || j0 > w_) {
        continue;
      }
      children[n++] = {node.angle, i0, j0, node.level - 1,
                       bound(grid, node.angle, i0, j0, node.level - 1)};
    }
  }
  std::stable_sort(children.begin(), children.begin() + n,
                   [](const Node& a, const Node& b) { return a.bound > b.bound; });
  for (int c = 0; c < n; ++c) {
    const bool worth = found_ ? children[c].bound > best_.bound : children[c].bound >= min_score_;
    if (!worth) {
      break;  // sorted: no later child is worth it either
    }
    branch(grid, children[c]);
  }
}

CoarseResult CoarseMatcher::search(const CoarseGrid& grid, const avm_point* points, size_t count,
                                   const Pose2& guess, const CoarseSearchOptions& o) {
  CoarseResult result;
  result.T_submap_keyframe = guess;
  evaluated_ = 0;
  found_ = false;
  min_score_ = o.min_score;
  exclude_i_ = o.exclude_i;
  exclude_j_ = o.exclude_j;
  exclude_r2_ =
      o.exclude_radius_cells < 0.0 ? -1.0 : o.exclude_radius_cells * o.exclude_radius_cells;
  w_ = static_cast<int>(std::ceil(o.window_m / o.resolution_m - 1e-9));
  result.half_width_cells = w_;

  // Keyframe points grouped by the grid's slot of their class.
  int slots = 0;
  for (int c = 1; c <= 254; ++c) {
    slots = std::max(slots, grid.slot(static_cast<uint8_t>(c)) + 1);
  }
  slots_ = static_cast<size_t>(slots);
  slot_begin_.assign(slots_ + 1, 0);
  count_ = 0;
  double d_max = 0.0;
  for (size_t i = 0; i < count; ++i) {
    if (!scored_class(points[i].class_id)) {
      continue;
    }
    ++count_;
    d_max = std::max(d_max, std::hypot(double{points[i].x}, double{points[i].y}));
    const int s = grid.slot(points[i].class_id);
    if (s >= 0) {
      ++slot_begin_[static_cast<size_t>(s) + 1];
    }
  }
  for (size_t s = 1; s < slot_begin_.size(); ++s) {
    slot_begin_[s] += slot_begin_[s - 1];
  }
  per_angle_ = static_cast<size_t>(slot_begin_.back());
  points_.resize(per_angle_);
  std::vector<int> fill(slot_begin_.begin(), slot_begin_.end() - 1);
  for (size_t i = 0; i < count; ++i) {
    if (scored_class(points[i].class_id) && grid.slot(points[i].class_id) >= 0) {
      points_[static_cast<size_t>(fill[static_cast<size_t>(grid.slot(points[i].class_id))]++)] =
          Eigen::Vector2d(points[i].x, points[i].y);
    }
  }
  if (count_ == 0 || per_angle_ == 0) {
    return result;
  }

  const double r = o.resolution_m;
  const double step =
      d_max > r ? std::acos(1.0 - r * r / (2.0 * d_max * d_max)) : std::max(o.window_rad, 1e-3);
  const int half_angles = o.window_rad > 0.0 ? static_cast<int>(std::ceil(o.window_rad / step)) : 0;
  const int angles = 2 * half_angles + 1;
  result.angles = angles;
  build_terms(grid, guess, angles, half_angles, step);

  const int top = grid.levels() - 1;
  std::vector<Node> roots;
  roots.reserve(static_cast<size_t>(angles));
  // The top level's blocks tile the window (one block per yaw when the grid's levels were
  // sized for it by coarse_levels()).
  const int block = 1 << top;
  for (int a = 0; a < angles; ++a) {
    for (int j0 = -w_; j0 <= w_; j0 += block) {
      for (int i0 = -w_; i0 <= w_; i0 += block) {
        roots.push_back({a, i0, j0, top, bound(grid, a, i0, j0, top)});
      }
    }
  }
  // Best bound first; equal bounds: the yaw nearest the guess first.
  std::stable_sort(roots.begin(), roots.end(), [&](const Node& a, const Node& b) {
    if (a.bound != b.bound) {
      return a.bound > b.bound;
    }
    return std::abs(a.angle - half_angles) < std::abs(b.angle - half_angles);
  });
  for (const Node& root : roots) {
    const bool worth = found_ ? root.bound > best_.bound : root.bound >= min_score_;
    if (!worth) {
      break;
    }
    branch(grid, root);
  }
  result.bounds_evaluated = evaluated_;
  if (found_) {
    result.found = true;
    result.score = best_.bound;
    result.best_i = best_.i0;
    result.best_j = best_.j0;
    result.T_submap_keyframe = {
        guess.x + best_.i0 * r, guess.y + best_.j0 * r,
        matchers::wrap_angle(guess.yaw + (best_.angle - half_angles) * step)};
  }
  return result;
}

}  // namespace avm::loops
