// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/frontend/keyframe_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace avm::frontend {
namespace {

constexpr int kFootprintSamples = 32;  // per side of the footprint's sample grid
constexpr int64_t kCellOffset = int64_t{1} << 23;  // cell indices biased to be non-negative

bool counts(uint8_t class_id) { return class_id != 0 && class_id != 255; }

}  // namespace

double planar_yaw(const Eigen::Isometry3d& T) {
  return std::atan2(T.linear()(1, 0), T.linear()(0, 0));
}

Eigen::Isometry3d planar_part(const Eigen::Isometry3d& T) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::AngleAxisd(planar_yaw(T), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  out.translation() = Eigen::Vector3d(T.translation().x(), T.translation().y(), 0.0);
  return out;
}

bool class_cell_key(double x, double y, uint8_t class_id, double inverse_cell_m, uint64_t* key) {
  const double cx = std::floor(x * inverse_cell_m);
  const double cy = std::floor(y * inverse_cell_m);
  if (!(std::abs(cx) < static_cast<double>(kCellOffset) &&
        std::abs(cy) < static_cast<double>(kCellOffset))) {
    return false;
  }
  const auto ix = static_cast<uint64_t>(static_cast<int64_t>(cx) + kCellOffset);
  const auto iy = static_cast<uint64_t>(static_cast<int64_t>(cy) + kCellOffset);
  *key = (ix << 32) | (iy << 8) | class_id;
  return true;
}

std::vector<std::string> validate(const KeyframeFilterOptions& o) {
  std::vector<std::string> problems;
  const auto need = [&](bool ok, const std::string& key, const std::string& what) {
    if (!ok) problems.push_back("frontend.keyframe." + key + ": " + what);
  };
  need(o.min_difference >= 0.0 && o.min_difference < 1.0, "min_difference",
       "expected a fraction in [0, 1)");
  need(o.cell_size_m >= 0.01 && o.cell_size_m <= 10.0, "cell_size_m",
       "expected 0.01 to 10 m");
  need(o.min_points >= 0, "min_points", "expected ≥ 0");
  need(o.max_translation_m > 0.0, "max_translation_m", "expected > 0 m");
  need(o.max_rotation_deg > 0.0 && o.max_rotation_deg <= 360.0, "max_rotation_deg",
       "expected (0, 360] deg");
  need(o.max_interval_s >= 0.0, "max_interval_s", "expected ≥ 0 s (0 = off)");
  return problems;
}

Footprint bev_footprint(const rig::BevGeometry& bev) {
  const Eigen::Vector2d a = bev.base_from_pixel({-0.5, -0.5});
  const Eigen::Vector2d b = bev.base_from_pixel({bev.width_px - 0.5, bev.height_px - 0.5});
  return Footprint{std::min(a.x(), b.x()), std::max(a.x(), b.x()), std::min(a.y(), b.y()),
                   std::max(a.y(), b.y())};
}

const char* keyframe_reason_name(KeyframeReason reason) {
  switch (reason) {
    case KeyframeReason::kNone:
      return "none";
    case KeyframeReason::kFirst:
      return "first";
    case KeyframeReason::kDifference:
      return "difference";
    case KeyframeReason::kTranslation:
      return "translation";
    case KeyframeReason::kRotation:
      return "rotation";
    case KeyframeReason::kInterval:
      return "interval";
  }
  return "none";
}

KeyframeFilter::KeyframeFilter(const KeyframeFilterOptions& options, const Footprint& footprint)
    : options_(options), footprint_(footprint) {
  const std::vector<std::string> problems = validate(options);
  if (!problems.empty()) {
    throw std::invalid_argument(problems.front());
  }
}

std::vector<uint64_t> KeyframeFilter::cells(const Eigen::Isometry3d& T_k_f,
                                            const avm_point* points, size_t count) const {
  std::vector<uint64_t> out;
  out.reserve(count);
  const double inv = 1.0 / options_.cell_size_m;
  for (size_t i = 0; i < count; ++i) {
    const avm_point& p = points[i];
    if (!counts(p.class_id)) continue;
    const Eigen::Vector3d q = T_k_f * Eigen::Vector3d(p.x, p.y, 0.0);
    uint64_t key = 0;
    if (class_cell_key(q.x(), q.y(), p.class_id, inv, &key)) {
      out.push_back(key);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

double KeyframeFilter::footprint_difference(const Eigen::Isometry3d& T_k_f) const {
  if (footprint_.empty()) {
    return 0.0;  // no BEV geometry: nothing to compare, the fallbacks decide
  }
  int outside = 0;
  for (int i = 0; i < kFootprintSamples; ++i) {
    for (int j = 0; j < kFootprintSamples; ++j) {
      const double x = footprint_.x_min + (i + 0.5) * (footprint_.x_max - footprint_.x_min) /
                                              kFootprintSamples;
      const double y = footprint_.y_min + (j + 0.5) * (footprint_.y_max - footprint_.y_min) /
                                              kFootprintSamples;
      const Eigen::Vector3d q = T_k_f * Eigen::Vector3d(x, y, 0.0);
      const bool inside = q.x() >= footprint_.x_min && q.x() <= footprint_.x_max &&
                          q.y() >= footprint_.y_min && q.y() <= footprint_.y_max;
      outside += inside ? 0 : 1;
    }
  }
  return static_cast<double>(outside) / (kFootprintSamples * kFootprintSamples);
}

KeyframeDecision KeyframeFilter::measure(const Eigen::Isometry3d& T_odom_base,
                                         const avm_point* points, size_t count) const {
  KeyframeDecision d;
  if (!has_keyframe_) {
    d.difference = 1.0;
    return d;
  }
  const Eigen::Isometry3d T_k_f = planar_part(T_odom_keyframe_).inverse() * planar_part(T_odom_base);
  const std::vector<uint64_t> frame_cells = cells(T_k_f, points, count);
  const auto min_points = static_cast<size_t>(options_.min_points);
  if (frame_cells.empty() || count < min_points || keyframe_points_ < min_points ||
      keyframe_cells_.empty()) {
    d.footprint = true;
    d.difference = footprint_difference(T_k_f);
    return d;
  }
  size_t fresh = 0;
  for (const uint64_t cell : frame_cells) {
    fresh += std::binary_search(keyframe_cells_.begin(), keyframe_cells_.end(), cell) ? 0 : 1;
  }
  d.difference = static_cast<double>(fresh) / static_cast<double>(frame_cells.size());
  return d;
}

KeyframeDecision KeyframeFilter::consider(int64_t stamp_ns, const Eigen::Isometry3d& T_odom_base,
                                          const avm_point* points, size_t count) {
  KeyframeDecision d = measure(T_odom_base, points, count);
  if (!has_keyframe_) {
    d.keyframe = true;
    d.reason = KeyframeReason::kFirst;
  } else {
    const Eigen::Isometry3d T_k_f = planar_part(T_odom_keyframe_).inverse() * planar_part(T_odom_base);
    const double translation = T_k_f.translation().head<2>().norm();
    const double rotation_deg = std::abs(planar_yaw(T_k_f)) * 180.0 / M_PI;
    const double interval_s = static_cast<double>(stamp_ns - keyframe_stamp_ns_) * 1e-9;
    if (d.difference > options_.min_difference) {
      d.reason = KeyframeReason::kDifference;
    } else if (translation > options_.max_translation_m) {
      d.reason = KeyframeReason::kTranslation;
    } else if (rotation_deg > options_.max_rotation_deg) {
      d.reason = KeyframeReason::kRotation;
    } else if (options_.max_interval_s > 0.0 && interval_s > options_.max_interval_s) {
      d.reason = KeyframeReason::kInterval;
    }
    d.keyframe = d.reason != KeyframeReason::kNone;
  }
  if (d.keyframe) {
    has_keyframe_ = true;
    keyframe_stamp_ns_ = stamp_ns;
    T_odom_keyframe_ = T_odom_base;
    keyframe_cells_ = cells(Eigen::Isometry3d::Identity(), points, count);
    keyframe_points_ = count;
  }
  return d;
}

}  // namespace avm::frontend
