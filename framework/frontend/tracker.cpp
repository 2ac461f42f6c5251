// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/frontend/tracker.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "framework/rig/sdk_rig.h"

namespace avm::frontend {
namespace {

// The fusion mode's planar T_odom_base at `stamp_ns`, and its covariance into *covariance.
Eigen::Isometry3d predicted(const sdk::FusionMode& fusion, int64_t stamp_ns,
                            avm_covariance* covariance) {
  const avm_stamped_pose p = fusion.predict(stamp_ns);
  *covariance = p.covariance;
  return planar_part(rig::from_avm_pose(p.pose));
}

// The planar covariance's measured directions (variance < kUnmeasuredMatchVariance) times
// `scale`, capped there; an unmeasured direction (a degenerate aisle) stays as the matcher
// reported it, as does every non-planar entry.
void scale_measured(double scale, avm_covariance* covariance) {
  if (scale == 1.0) return;
  const Eigen::Matrix3d planar = rig::planar_covariance(*covariance);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(0.5 * (planar + planar.transpose()));
  Eigen::Vector3d values = eigen.eigenvalues();
  for (int i = 0; i < 3; ++i) {
    if (values[i] < kUnmeasuredMatchVariance) {
      values[i] = std::min(scale * values[i], kUnmeasuredMatchVariance);
    }
  }
  const Eigen::Matrix3d scaled =
      eigen.eigenvectors() * values.asDiagonal() * eigen.eigenvectors().transpose();
  constexpr int kIndex[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) covariance->m[kIndex[r] * 6 + kIndex[c]] = scaled(r, c);
  }
}

// d² of `measured` from `guess` (see tracker.h); nullopt when S is not positive definite.
std::optional<double> mahalanobis2(const Eigen::Isometry3d& guess, const avm_covariance& P,
                                   const Eigen::Isometry3d& measured, const avm_covariance& R) {
  const Eigen::Isometry3d d = guess.inverse() * measured;
  const double yaw = std::atan2(d.linear()(1, 0), d.linear()(0, 0));
  // Planar SE(2) log: the translation through the inverse left Jacobian of the yaw.
  const double half = 0.5 * yaw;
  const double a = std::abs(yaw) < 1e-9 ? 1.0 : half * std::cos(half) / std::sin(half);
  const Eigen::Vector3d delta(a * d.translation().x() + half * d.translation().y(),
                              -half * d.translation().x() + a * d.translation().y(), yaw);
  const Eigen::Matrix3d S = rig::planar_covariance(P) + rig::planar_covariance(R);
  const Eigen::LLT<Eigen::Matrix3d> llt(S);
  if (llt.info() != Eigen::Success || !delta.allFinite()) return std::nullopt;
  return delta.dot(llt.solve(delta));
}

}  // namespace

std::vector<avm_point> voxel_filter(const avm_point* points, size_t count, double voxel_m) {
  std::vector<avm_point> out;
  if (voxel_m <= 0.0) {
    for (size_t i = 0; i < count; ++i) {
      if (points[i].class_id != 0 && points[i].class_id != 255) out.push_back(points[i]);
    }
    return out;
  }
  struct Entry {
    uint64_t key;
    uint32_t index;
  };
  std::vector<Entry> entries;
  entries.reserve(count);
  const double inv = 1.0 / voxel_m;
  for (size_t i = 0; i < count; ++i) {
    const avm_point& p = points[i];
    uint64_t key = 0;
    if (p.class_id != 0 && p.class_id != 255 && class_cell_key(p.x, p.y, p.class_id, inv, &key)) {
      entries.push_back({key, static_cast<uint32_t>(i)});
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.key != b.key ? a.key < b.key : a.index < b.index;
  });
  for (size_t i = 0; i < entries.size();) {
    size_t j = i;
    double x = 0.0, y = 0.0, z = 0.0, w = 0.0;
    for (; j < entries.size() && entries[j].key == entries[i].key; ++j) {
      const avm_point& p = points[entries[j].index];
      x += p.x;
      y += p.y;
      z += p.z;
      w += p.weight;
    }
    const double n = static_cast<double>(j - i);
    avm_point q = points[entries[i].index];
    q.x = static_cast<float>(x / n);
    q.y = static_cast<float>(y / n);
    q.z = static_cast<float>(z / n);
    q.weight = static_cast<float>(w / n);
    out.push_back(q);
    i = j;
  }
  return out;
}

std::vector<std::string> validate(const TrackerOptions& o) {
  std::vector<std::string> problems = validate(o.keyframe);
  if (o.local_map_keyframes < 1 || o.local_map_keyframes > 1000) {
    problems.push_back("frontend.tracking.local_map_keyframes: expected 1 to 1000");
  }
  if (o.min_match_points < 3) {
    problems.push_back("frontend.tracking.min_match_points: expected ≥ 3");
  }
  if (!(o.voxel_m >= 0.0 && o.voxel_m <= 1.0)) {
    problems.push_back("frontend.tracking.voxel_m: expected 0 to 1 m (0 = off)");
  }
  if (!(o.match_gate >= 0.0)) {
    problems.push_back("frontend.tracking.match_gate: expected ≥ 0 (0 = off)");
  }
  if (!(o.match_covariance_scale > 0.0 && std::isfinite(o.match_covariance_scale))) {
    problems.push_back("frontend.tracking.match_covariance_scale: expected a finite number > 0");
  }
  return problems;
}

Tracker::Tracker(const TrackerOptions& options, const sdk::FusionMode* fusion,
                 const sdk::Matcher* matcher, const Footprint& footprint)
    : options_(options), fusion_(fusion), matcher_(matcher), filter_(options.keyframe, footprint) {
  const std::vector<std::string> problems = validate(options);
  if (!problems.empty()) {
    throw std::invalid_argument(problems.front());
  }
  if (fusion_ == nullptr) {
    throw std::invalid_argument("tracking needs a fusion mode (fusion.plugin)");
  }
}

const TrackedFrame& Tracker::track(int64_t stamp_ns, const avm_point_cloud_view& points) {
  if (stats_.frames > 0 && stamp_ns <= last_.stamp_ns) {
    throw std::invalid_argument("tracking: frame stamp " + std::to_string(stamp_ns) +
                                " ns is not after the previous frame's " +
                                std::to_string(last_.stamp_ns) + " ns");
  }
  TrackedFrame frame;
  frame.stamp_ns = stamp_ns;
  const Eigen::Isometry3d prediction = predicted(*fusion_, stamp_ns, &frame.covariance);
  frame.guess =
      last_prediction_
          ? Eigen::Isometry3d(last_.T_odom_base * (last_prediction_->inverse() * prediction))
          : prediction;
  frame.T_odom_base = frame.guess;

  source_ = voxel_filter(points.points, points.count, options_.voxel_m);
  if (matcher_ != nullptr && !local_map_.empty() &&
      source_.size() >= static_cast<size_t>(options_.min_match_points)) {
    frame.attempted = true;
    frame.match =
        matcher_->match_target(avm_point_cloud_view{stamp_ns, source_.data(), source_.size()},
                               rig::to_avm_pose(frame.guess));
    ++stats_.attempted;
    scale_measured(options_.match_covariance_scale, &frame.match.covariance);
    if (frame.match.converged != 0) {
      frame.matched = true;
      frame.T_odom_base = planar_part(rig::from_avm_pose(frame.match.T_target_source));
      ++stats_.matched;
      stats_.degenerate += frame.match.degenerate != 0 ? 1 : 0;
      score_sum_ += frame.match.score;
      avm_stamped_pose measured{};
      measured.stamp_ns = stamp_ns;
      measured.pose = rig::to_avm_pose(frame.T_odom_base);
      measured.covariance = frame.match.covariance;
      if (const auto d2 = mahalanobis2(frame.guess, frame.covariance, frame.T_odom_base,
                                       frame.match.covariance)) {
        frame.mahalanobis2 = *d2;
        if (options_.match_gate > 0.0 && *d2 > options_.match_gate) {
          frame.match_inflation = *d2 / options_.match_gate;
          for (double& v : measured.covariance.m) v *= frame.match_inflation;
          ++stats_.gated;
        }
      }
      fusion_->correct(measured);
      // The fusion mode's estimate after the correction: the match weighed against the
      // prediction by their covariances (modes that reset to the measurement return it).
      // Corrections always come from here, so the mode's odom is the tracker's.
      frame.T_odom_base = predicted(*fusion_, stamp_ns, &frame.covariance);
    }
  }
  // P(t) after the correction: the next frame's predicted motion starts here.
  last_prediction_ = frame.matched ? frame.T_odom_base : prediction;

  frame.keyframe = filter_.consider(stamp_ns, frame.T_odom_base, points.points, points.count);
  if (frame.keyframe.keyframe) {
    Keyframe kf;
    kf.id = next_keyframe_id_++;
    kf.stamp_ns = stamp_ns;
    kf.T_odom_base = frame.T_odom_base;
    kf.reason = frame.keyframe.reason;
    kf.difference = frame.keyframe.difference;
    kf.points = source_;
    kf.point_count = source_.size();
    frame.keyframe_id = kf.id;
    local_.push_back(std::move(kf));
    while (local_.size() > static_cast<size_t>(options_.local_map_keyframes)) {
      local_.pop_front();
    }
    rebuild_local_map();
    ++stats_.keyframes;
  }
  ++stats_.frames;
  stats_.mean_score = stats_.matched > 0 ? score_sum_ / static_cast<double>(stats_.matched) : 0.0;
  last_ = frame;
  return last_;
}

void Tracker::rebuild_local_map() {
  std::vector<avm_point> merged;
  for (const Keyframe& kf : local_) {
    const Eigen::Isometry3d& T = kf.T_odom_base;
    for (const avm_point& p : kf.points) {
      const Eigen::Vector3d q = T * Eigen::Vector3d(p.x, p.y, p.z);
      avm_point out = p;
      out.x = static_cast<float>(q.x());
      out.y = static_cast<float>(q.y());
      out.z = static_cast<float>(q.z());
      merged.push_back(out);
    }
  }
  local_map_ = voxel_filter(merged.data(), merged.size(), options_.voxel_m);
  if (matcher_ != nullptr && !local_map_.empty()) {
    matcher_->set_target(
        avm_point_cloud_view{local_.back().stamp_ns, local_map_.data(), local_map_.size()});
  }
}

}  // namespace avm::frontend
