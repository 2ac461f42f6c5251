// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Coarse correlative search of a keyframe against a submap (the loop guess is off by the drift
// since the submap was built: metres and degrees, beyond ICP's basin of ~0.5 m).
//
// Likelihood grids (one per class present in the submap; Olson 2009, "Real-time correlative
// scan matching"): on cells of size r (coarse_resolution_m) in the submap frame,
//   L_c(cell) = exp(−d² / 2σ²),  d = distance from the cell centre to the nearest submap point
//   of class c (0 beyond 3σ), stored as uint8 (×255, rounded).
// Score of a pose T = T_submap_keyframe for the keyframe points p_i (classes 1..254, N of them):
//   S(T) = (1/N) Σ_i L_{c_i}(cell of T·p_i)      ∈ [0, 1]
// (a point whose class the submap lacks, or that falls outside the grid, adds 0).
//
// Search space around the guess G = (x_g, y_g, θ_g): yaw θ_k = θ_g + k·δθ for |k| ≤ ⌈Θ/δθ⌉
// with δθ = acos(1 − r² / 2 d_max²), d_max the keyframe's farthest point from base_link (a
// step moves no point by more than one cell; Hess et al. 2016, Cartographer), and translations
// (x_g + i·r, y_g + j·r), |i|, |j| ≤ w = ⌈W/r⌉ (W = search_window_m, Θ = search_window_rad):
// a square window in the submap frame.
//
// Exact maximisation by branch and bound over that discrete space (Hess et al. 2016, §V): the
// max-pyramid M^h_c(x, y) = max over 0 ≤ dx, dy < 2^h of L_c(x + dx, y + dy) bounds the score of
// every translation in the block [i0, i0 + 2^h) × [j0, j0 + 2^h) of one yaw by
//   B(k, i0, j0, h) = (1/N) Σ_i M^h_{c_i}(cell of R(θ_k) p_i + t_g + (i0, j0)·r) ≥ S(...)
// (M^0 = L: the leaves' bound is their score). Blocks are split in four, best bound first, and
// pruned when their bound cannot beat the best leaf found so far (or min_score before any):
// the result is the global maximum of S over the space, or none when it stays below
// min_score. Ties go to the first found in a fixed order (yaw roots by bound, then by index;
// children by bound, then x before y), so the result is deterministic.
//
// Evaluation: per yaw, keyframe points of one class that fall in the same cell are one term
// weighted by their count. A block sums without per-term range checks in each axis its terms all
// lie inside the padded grid in; otherwise the rows are clipped by binary search (a slot's terms
// are sorted by row) and only the columns are checked per term. The sums are integers, so every
// way is exact.
//
// Memory: per class present and level h ≤ H (2^H ≥ 2w + 1), one byte per cell over the
// submap's bounding box (+3σ) padded by 2^H − 1 cells on its low sides. Not thread-safe per
// CoarseMatcher (reused buffers); a CoarseGrid is immutable once built.
#ifndef AVM_PLUGINS_LOOPS_CORE_COARSE_SEARCH_H_
#define AVM_PLUGINS_LOOPS_CORE_COARSE_SEARCH_H_

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "avm/sdk/abi.h"
#include "plugins/matchers/core/planar_pose.h"

namespace avm::loops {

using matchers::Pose2;

struct CoarseSearchOptions {
  double resolution_m = 0.1;                // r [m]
  double sigma_m = 0.15;                    // σ [m]
  double window_m = 4.0;                    // W [m]
  double window_rad = 0.10471975511965977;  // Θ [rad] (6°)
  double min_score = 0.3;                   // in [0, 1]
  // Exclusion (the ambiguity test's second search): translations within exclude_radius_cells
  // cells of (exclude_i, exclude_j) — offsets from the guess, in cells, any yaw — are not
  // candidates. Off when exclude_radius_cells < 0.
  int exclude_i = 0;
  int exclude_j = 0;
  double exclude_radius_cells = -1.0;
};

// Levels H + 1 of the max-pyramid for a window of `window_m` at `resolution_m`.
int coarse_levels(double window_m, double resolution_m);

class CoarseGrid {
 public:
  // Points in the submap frame; classes 0 and 255 are skipped.
  CoarseGrid(const avm_point* points, size_t count, double resolution_m, double sigma_m,
             int levels);

  // The class's slot, -1 when the submap has no point of that class.
  int slot(uint8_t class_id) const { return slot_of_[class_id]; }
  int levels() const { return levels_; }
  double resolution_m() const { return resolution_m_; }
  const Eigen::Vector2d& origin() const { return origin_; }  // corner of cell (0, 0) [m]
  int width() const { return width_; }
  int height() const { return height_; }
  int pad() const { return pad_; }
  int stride() const { return stride_; }
  // M^level of `slot`, row-major over the padded domain x ∈ [−pad, width), y ∈ [−pad, height):
  // cell (x, y) at index (x + pad) + (y + pad) · stride.
  const uint8_t* level(int slot, int level) const { return data_[index(slot, level)].data(); }
  size_t bytes() const;

 private:
  size_t index(int slot, int level) const {
    return static_cast<size_t>(slot) * static_cast<size_t>(levels_) + static_cast<size_t>(level);
  }

  double resolution_m_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int width_ = 0;
  int height_ = 0;
  int pad_ = 0;
  int stride_ = 0;
  int levels_ = 1;
  std::array<int16_t, 256> slot_of_{};
  std::vector<std::vector<uint8_t>> data_;  // [slot · levels + level]
};

struct CoarseResult {
  bool found = false;       // a pose reached min_score
  Pose2 T_submap_keyframe;  // the best pose (the guess when none was found)
  int best_i = 0;           // its translation offset from the guess [cells]
  int best_j = 0;
  double score = -1.0;  // S at that pose; -1 when none was found
  int64_t bounds_evaluated = 0;
  int angles = 0;            // 2 K + 1
  int half_width_cells = 0;  // w
};

class CoarseMatcher {
 public:
  // Keyframe points in base_link; guess G = T_submap_keyframe. `options.window_m` and
  // `resolution_m` must match the grid's (its levels cover the window).
  CoarseResult search(const CoarseGrid& grid, const avm_point* points, size_t count,
                      const Pose2& guess, const CoarseSearchOptions& options);

 private:
  struct Node {
    int angle;
    int i0;
    int j0;
    int level;
    double bound;
  };
  double bound(const CoarseGrid& grid, int angle, int i0, int j0, int level);
  // Whether every translation of the node lies in the exclusion disc (a leaf: whether it does).
  bool excluded(const Node& node) const;
  void branch(const CoarseGrid& grid, const Node& node);

  // The terms of one yaw: distinct cells per slot at translation offset (0, 0), each with the
  // number of keyframe points in it; terms_[term_begin_[a · slots + s] ..
  // term_begin_[a · slots + s + 1]) are yaw a's of slot s. `offset` = y · stride + x.
  struct Term {
    int32_t x;
    int32_t y;
    int64_t offset;
    int32_t weight;
  };
  struct Extent {  // of one yaw's terms [cells]
    int32_t min_x, max_x, min_y, max_y;
  };
  void build_terms(const CoarseGrid& grid, const Pose2& guess, int angles, int half_angles,
                   double step);

  // The keyframe points sorted by slot: slot_begin_[s] .. slot_begin_[s + 1] are slot s's.
  std::vector<Eigen::Vector2d> points_;
  std::vector<int> slot_begin_;
  size_t count_ = 0;  // N, points of classes 1..254 (those of absent classes included)
  std::vector<Term> terms_;
  std::vector<uint64_t> cell_keys_;  // build_terms' scratch: one slot's cells at one yaw
  std::vector<size_t> term_begin_;
  std::vector<Extent> extent_;  // per yaw
  size_t slots_ = 0;
  size_t per_angle_ = 0;
  int w_ = 0;
  double min_score_ = 0.0;
  int exclude_i_ = 0;
  int exclude_j_ = 0;
  double exclude_r2_ = -1.0;  // squared radius [cells²]; < 0: no exclusion
  bool found_ = false;
  Node best_{};
  int64_t evaluated_ = 0;
};

}  // namespace avm::loops

#endif  // AVM_PLUGINS_LOOPS_CORE_COARSE_SEARCH_H_
