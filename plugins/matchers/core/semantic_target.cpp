// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/matchers/core/semantic_target.h"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <nanoflann.hpp>
#include <stdexcept>
#include <string>

#include "plugins/matchers/core/icp_options.h"

namespace avm::matchers {
namespace {

// nanoflann's dataset adaptor over interleaved x, y floats.
struct XyAdaptor {
  const std::vector<float>* xy;
  size_t kdtree_get_point_count() const { return xy->size() / 2; }
  float kdtree_get_pt(size_t i, size_t dim) const { return (*xy)[2 * i + dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box& /*bb*/) const {
    return false;
  }
};

// The single nearest neighbour strictly inside an initial squared radius (prunes the search).
class NearestWithin {
 public:
  explicit NearestWithin(float max_d2) : best_d2_(max_d2) {}
  bool full() const { return true; }
  float worstDist() const { return best_d2_; }
  bool addPoint(float d2, uint32_t index) {
    if (d2 < best_d2_ || (d2 == best_d2_ && found_ && index < best_)) {
      best_d2_ = d2;
      best_ = index;
      found_ = true;
    }
    return true;
  }
  bool found() const { return found_; }
  uint32_t best() const { return best_; }
  float best_d2() const { return best_d2_; }

 private:
  float best_d2_;
  uint32_t best_ = 0;
  bool found_ = false;
};

// Accumulates the first and second moments of the neighbours within a radius.
class MomentsWithin {
 public:
  MomentsWithin(float radius2, const std::vector<float>* xy) : radius2_(radius2), xy_(xy) {}
  bool full() const { return true; }
  float worstDist() const { return radius2_; }
  bool addPoint(float d2, uint32_t index) {
    if (d2 < radius2_) {
      const double px = (*xy_)[2 * size_t{index}];
      const double py = (*xy_)[2 * size_t{index} + 1];
      ++n_;
      sx_ += px;
      sy_ += py;
      sxx_ += px * px;
      sxy_ += px * py;
      syy_ += py * py;
    }
    return true;
  }
  size_t size() const { return n_; }
  Eigen::Vector2d mean() const { return Eigen::Vector2d(sx_, sy_) / static_cast<double>(n_); }
  // About the query point q, to keep the moments well-conditioned: callers shift first.
  Eigen::Matrix2d covariance() const {
    const Eigen::Vector2d m = mean();
    const double n = static_cast<double>(n_);
    Eigen::Matrix2d C;
    C << sxx_ / n - m.x() * m.x(), sxy_ / n - m.x() * m.y(), sxy_ / n - m.x() * m.y(),
        syy_ / n - m.y() * m.y();
    return C;
  }

 private:
  float radius2_;
  const std::vector<float>* xy_;
  size_t n_ = 0;
  double sx_ = 0.0, sy_ = 0.0, sxx_ = 0.0, sxy_ = 0.0, syy_ = 0.0;
};

constexpr size_t kMinLinePoints = 5;

}  // namespace

struct ClassCloud::Tree {
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, XyAdaptor>,
                                                    XyAdaptor, 2, uint32_t>;
  explicit Tree(const std::vector<float>* xy)
      : adaptor{xy}, index(2, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
  XyAdaptor adaptor;
  Index index;
};

ClassCloud::ClassCloud(uint8_t class_id) : class_id_(class_id) {}
ClassCloud::~ClassCloud() = default;

long ClassCloud::nearest(double qx, double qy, double max_d2, double* d2) const {
  const float q[2] = {static_cast<float>(qx), static_cast<float>(qy)};
  NearestWithin result(static_cast<float>(max_d2));
  tree_->index.findNeighbors(result, q, nanoflann::SearchParams(32, 0.0f, false));
  if (!result.found()) {
    return -1;
  }
  *d2 = result.best_d2();
  return static_cast<long>(result.best());
}

void ClassCloud::build(double line_radius_m, double line_max_eigen_ratio) {
  tree_ = std::make_unique<Tree>(&xy_);
  lines_.assign(size(), LocalLine{});
  const float radius2 = static_cast<float>(line_radius_m * line_radius_m);
  for (size_t i = 0; i < size(); ++i) {
    const float q[2] = {x(i), y(i)};
    MomentsWithin moments(radius2, &xy_);
    tree_->index.findNeighbors(moments, q, nanoflann::SearchParams(32, 0.0f, false));
    LocalLine& line = lines_[i];
    line.cx = q[0];
    line.cy = q[1];
    if (moments.size() < kMinLinePoints) {
      continue;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(moments.covariance());
    const double lmin = std::max(0.0, eig.eigenvalues()(0));
    const double lmax = eig.eigenvalues()(1);
    if (!(lmax > 0.0) || lmin > line_max_eigen_ratio * lmax) {
      continue;
    }
    Eigen::Vector2d n = eig.eigenvectors().col(0).normalized();
    if (n.x() < 0.0 || (n.x() == 0.0 && n.y() < 0.0)) {
      n = -n;
    }
    const Eigen::Vector2d c = moments.mean();
    line.cx = static_cast<float>(c.x());
    line.cy = static_cast<float>(c.y());
    line.nx = static_cast<float>(n.x());
    line.ny = static_cast<float>(n.y());
  }
}

void SemanticTarget::clear() {
  clouds_.clear();
  slot_ = filled_slots();
  point_count_ = 0;
}

void SemanticTarget::build(const avm_point* points, size_t count, double line_radius_m,
                           double line_max_eigen_ratio) {
  clear();
  if (count > 0 && points == nullptr) {
    throw std::invalid_argument("target: " + std::to_string(count) + " points but no data");
  }
  std::array<size_t, 256> per_class{};
  for (size_t i = 0; i < count; ++i) {
    const avm_point& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.weight)) {
      throw std::invalid_argument("target point " + std::to_string(i) +
                                  ": x, y or weight is not finite");
    }
    if (p.class_id != kBackgroundClass && p.class_id != kIgnoreClass) {
      ++per_class[p.class_id];
    }
  }
  for (int c = 1; c < kIgnoreClass; ++c) {
    if (per_class[c] > 0) {
      slot_[c] = static_cast<int16_t>(clouds_.size());
      clouds_.push_back(std::make_unique<ClassCloud>(static_cast<uint8_t>(c)));
      clouds_.back()->xy_.reserve(2 * per_class[c]);
      point_count_ += per_class[c];
    }
  }
  for (size_t i = 0; i < count; ++i) {
    const avm_point& p = points[i];
    if (slot_[p.class_id] >= 0) {
      clouds_[static_cast<size_t>(slot_[p.class_id])]->add(p.x, p.y);
    }
  }
  for (auto& cloud : clouds_) {
    cloud->build(line_radius_m, line_max_eigen_ratio);
  }
}

}  // namespace avm::matchers
