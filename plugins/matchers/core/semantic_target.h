// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The target of a semantic match (a local map of recent keyframes): its points split by class,
// one 2-D KD-tree per class (nanoflann; points on the floor, z ignored), and at every point the
// local line of its same-class neighbourhood.
//
// Local line (Pauly et al. 2002, surface variation; here in 2-D): the neighbours N of point q
// within `line_radius_m` (q included) give the centroid c and covariance
//   C = 1/|N| Σ (p − c)(p − c)ᵀ  with eigenvalues λ_min ≤ λ_max and unit eigenvectors e_min, e_max.
// The neighbourhood is a line when |N| ≥ 5 and λ_min ≤ line_max_eigen_ratio · λ_max; then the
// line passes through c with normal n = e_min (sign: n.x > 0, or n.y > 0 when n.x = 0). Painted
// lines are stripes ~0.15 m wide: a radius well above the width puts c on the stripe's centre
// line. A point whose neighbourhood is not a line (an arrow head, a line end in a blob, an
// isolated dot) is a blob: matched to its own position in both directions.
//
// Classes 0 (background) and 255 (ignore) are dropped; every other class id is kept. Points are
// copied: the caller's view may go away after build(). Coordinates are stored as float, as they
// come (avm_point). Not thread-safe while building; const queries may run concurrently.
#ifndef AVM_PLUGINS_MATCHERS_CORE_SEMANTIC_TARGET_H_
#define AVM_PLUGINS_MATCHERS_CORE_SEMANTIC_TARGET_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "avm/sdk/abi.h"

namespace avm::matchers {

// The local structure at one target point.
struct LocalLine {
  float cx = 0.0f;  // centroid of the neighbourhood [m] (the point itself for a blob)
  float cy = 0.0f;
  float nx = 0.0f;  // unit normal of the line; (0, 0) for a blob
  float ny = 0.0f;
  bool is_line() const { return nx != 0.0f || ny != 0.0f; }
};

// The points of one class and their KD-tree.
class ClassCloud {
 public:
  explicit ClassCloud(uint8_t class_id);
  ~ClassCloud();
  ClassCloud(const ClassCloud&) = delete;
  ClassCloud& operator=(const ClassCloud&) = delete;

  uint8_t class_id() const { return class_id_; }
  size_t size() const { return xy_.size() / 2; }
  float x(size_t i) const { return xy_[2 * i]; }
  float y(size_t i) const { return xy_[2 * i + 1]; }
  const LocalLine& line(size_t i) const { return lines_[i]; }

  // The index of the point nearest to (qx, qy) with squared distance < max_d2, or -1; its
  // squared distance in *d2.
  long nearest(double qx, double qy, double max_d2, double* d2) const;

 private:
  friend class SemanticTarget;
  struct Tree;
  void add(float px, float py) {
    xy_.push_back(px);
    xy_.push_back(py);
  }
  void build(double line_radius_m, double line_max_eigen_ratio);

  uint8_t class_id_;
  std::vector<float> xy_;  // x0, y0, x1, y1, ... [m]
  std::vector<LocalLine> lines_;
  std::unique_ptr<Tree> tree_;
};

class SemanticTarget {
 public:
  // Replaces the content with `points` (throws std::invalid_argument naming the first point
  // whose x, y or weight is not finite; the target is then empty).
  void build(const avm_point* points, size_t count, double line_radius_m,
             double line_max_eigen_ratio);
  void clear();

  bool empty() const { return clouds_.empty(); }
  // Points of classes 1..254.
  size_t point_count() const { return point_count_; }
  // The cloud of `class_id`, or null (none of that class, or class 0 / 255).
  const ClassCloud* cloud(uint8_t class_id) const {
    return slot_[class_id] < 0 ? nullptr : clouds_[static_cast<size_t>(slot_[class_id])].get();
  }
  const std::vector<std::unique_ptr<ClassCloud>>& clouds() const { return clouds_; }

 private:
  std::vector<std::unique_ptr<ClassCloud>> clouds_;  // ascending class id
  std::array<int16_t, 256> slot_ = filled_slots();
  size_t point_count_ = 0;

  static std::array<int16_t, 256> filled_slots() {
    std::array<int16_t, 256> s{};
    s.fill(-1);
    return s;
  }
};

}  // namespace avm::matchers

#endif  // AVM_PLUGINS_MATCHERS_CORE_SEMANTIC_TARGET_H_
