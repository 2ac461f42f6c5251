// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/loops/core/loop_detector.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <stdexcept>

namespace avm::loops {
namespace {

using matchers::compose;
using matchers::planar_of;
using matchers::to_avm_pose;

void set_reason(avm_loop_candidate* row, const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::vsnprintf(row->reason, sizeof row->reason, format, args);
  va_end(args);
}

avm_loop_candidate empty_row(int64_t keyframe_id, int64_t submap_id) {
  avm_loop_candidate row{};
  row.keyframe_id = keyframe_id;
  row.submap_id = submap_id;
  row.T_submap_keyframe = to_avm_pose({}, 0.0);
  row.distance_m = -1.0;
  row.keyframe_prescore = -1.0;
  row.submap_prescore = -1.0;
  row.coarse_score = -1.0;
  row.score = -1.0;
  return row;
}

}  // namespace

LoopDetector::LoopDetector(const LoopOptions& options, std::string name)
    : options_(options),
      who_(std::move(name)),
      coarse_levels_(coarse_levels(options.search_window_m, options.coarse_resolution_m)),
      store_(options.search_radius_m) {
  const std::vector<std::string> problems = validate_loop_options(options_);
  if (!problems.empty()) {
    std::string message = who_ + ": ";
    for (size_t i = 0; i < problems.size(); ++i) {
      message += (i ? "; " : "") + problems[i];
    }
    throw sdk::invalid_argument(message);
  }
  coarse_options_.resolution_m = options_.coarse_resolution_m;
  coarse_options_.sigma_m = options_.coarse_sigma_m;
  coarse_options_.window_m = options_.search_window_m;
  coarse_options_.window_rad = options_.search_window_rad;
  coarse_options_.min_score = options_.min_coarse_score;
}

void LoopDetector::require_matcher(const char* call) const {
  if (!matcher_) {
    throw sdk::invalid_argument(who_ + ": " + call +
                                " before set_matcher (the kernel hands the detector its matcher "
                                "first)");
  }
}

void LoopDetector::set_matcher(sdk::Matcher matcher) {
  if (matcher_) {
    throw sdk::invalid_argument(who_ +
                                ": set_matcher called twice (the matcher is handed over "
                                "once)");
  }
  matcher_ = matcher;
}

void LoopDetector::add_submap(int64_t submap_id, const avm_point_cloud_view& points,
                              const avm_pose& T_map_submap) {
  require_matcher("add_submap");
  Pose2 T;
  if (!planar_of(T_map_submap, &T)) {
    throw sdk::invalid_argument(who_ + ": add_submap " + std::to_string(submap_id) +
                                ": T_map_submap is not finite or its quaternion is not unit");
  }
  try {
    store_.add(submap_id, points.points, points.count, T);
  } catch (const std::invalid_argument& e) {
    throw sdk::invalid_argument(who_ + ": add_submap: " + e.what());
  }
}

void LoopDetector::update_poses(const int64_t* submap_ids, const avm_pose* T_map_submap,
                                size_t count) {
  require_matcher("update_poses");
  std::vector<Pose2> poses(count);
  for (size_t i = 0; i < count; ++i) {
    if (!planar_of(T_map_submap[i], &poses[i])) {
      throw sdk::invalid_argument(who_ + ": update_poses: submap " + std::to_string(submap_ids[i]) +
                                  ": T_map_submap is not finite or its quaternion is not unit");
    }
  }
  const Pose2 before = store_.newest() != nullptr ? store_.newest()->T_map_submap : Pose2{};
  try {
    store_.update(submap_ids, poses.data(), count);
  } catch (const std::invalid_argument& e) {
    throw sdk::invalid_argument(who_ + ": " + e.what());
  }
  if (last_kept_ && store_.newest() != nullptr) {
    // U = T'_map_newest · T_map_newest⁻¹: the correction the optimizer applied at the head.
    const Pose2 U = compose(store_.newest()->T_map_submap, before.inverse());
    last_kept_->correction = compose(last_kept_->correction, U.inverse());
  }
}

double LoopDetector::prescore_of(const ClassCounts& counts) const {
  return prescore(counts, options_.class_weights, options_.min_class_points);
}

const CoarseGrid& LoopDetector::grid_for(const Submap& submap) {
  for (size_t i = 0; i < grids_.size(); ++i) {
    if (grids_[i].first == submap.id) {
      std::rotate(grids_.begin(), grids_.begin() + static_cast<std::ptrdiff_t>(i),
                  grids_.begin() + static_cast<std::ptrdiff_t>(i) + 1);
      return *grids_.front().second;
    }
  }
  if (grids_.size() == kGridCacheSize) {
    grids_.pop_back();
  }
  grids_.insert(grids_.begin(),
                {submap.id, std::make_unique<CoarseGrid>(submap.points.data(), submap.points.size(),
                                                         options_.coarse_resolution_m,
                                                         options_.coarse_sigma_m, coarse_levels_)});
  return *grids_.front().second;
}

void LoopDetector::match(const Submap& submap, const Pose2& T_map_keyframe,
                         avm_loop_candidate* row) {
  const Pose2 guess = compose(submap.T_map_submap.inverse(), T_map_keyframe);
  row->T_submap_keyframe = to_avm_pose(guess, 0.0);
  const CoarseResult coarse = coarse_.search(grid_for(submap), keyframe_points_.data(),
                                             keyframe_points_.size(), guess, coarse_options_);
  if (!coarse.found) {
    set_reason(row, "rejected: coarse score below %.3f", options_.min_coarse_score);
    return;
  }
  row->coarse_score = coarse.score;
  if (options_.max_ambiguity < 1.0) {
    CoarseSearchOptions second = coarse_options_;
    second.min_score = options_.max_ambiguity * coarse.score;
    second.exclude_i = coarse.best_i;
    second.exclude_j = coarse.best_j;
    second.exclude_radius_cells = options_.ambiguity_radius_m / options_.coarse_resolution_m;
    const CoarseResult other = coarse_.search(grid_for(submap), keyframe_points_.data(),
                                              keyframe_points_.size(), guess, second);
    if (other.found) {
      const Eigen::Vector2d apart(other.T_submap_keyframe.x - coarse.T_submap_keyframe.x,
                                  other.T_submap_keyframe.y - coarse.T_submap_keyframe.y);
      set_reason(row, "rejected: ambiguous: %.3f at %.2f m from the best %.3f", other.score,
                 apart.norm(), coarse.score);
      return;
    }
  }

  if (!has_matcher_target_ || matcher_target_ != submap.id) {
    has_matcher_target_ = false;
    matcher_->set_target({0, submap.points.data(), submap.points.size()});
    matcher_target_ = submap.id;
    has_matcher_target_ = true;
  }
  const avm_match_result m =
      matcher_->match_target({0, keyframe_points_.data(), keyframe_points_.size()},
                             to_avm_pose(coarse.T_submap_keyframe, 0.0));
  Pose2 refined;
  if (!planar_of(m.T_target_source, &refined)) {
    throw sdk::Error(AVM_ERROR_RUNTIME, who_ +
                                            ": the matcher returned a non-finite pose for "
                                            "keyframe " +
                                            std::to_string(keyframe_id_) + " against submap " +
                                            std::to_string(submap.id));
  }
  row->T_submap_keyframe = to_avm_pose(refined, 0.0);
  row->covariance = m.covariance;
  row->score = m.score;
  if (m.converged == 0) {
    set_reason(row, "rejected: not converged");
    return;
  }
  if (m.degenerate != 0) {
    set_reason(row, "rejected: degenerate");
    return;
  }
  if (m.overlap_points < options_.min_overlap_points) {
    set_reason(row, "rejected: overlap %d < %d points", m.overlap_points,
               options_.min_overlap_points);
    return;
  }
  if (m.score < options_.min_score) {
    set_reason(row, "rejected: score %.3f < %.3f", m.score, options_.min_score);
    return;
  }
  const Pose2 T_loop = compose(submap.T_map_submap, refined);  // map ← keyframe, by the loop
  const Pose2 correction = compose(T_loop, T_map_keyframe.inverse());
  if (options_.consistency_check && last_kept_ &&
      keyframe_id_ - last_kept_->keyframe_id <= options_.consistency_max_keyframe_gap &&
      keyframe_id_ >= last_kept_->keyframe_id) {
    const Pose2 predicted = compose(last_kept_->correction, T_map_keyframe);
    const Eigen::Vector3d delta = predicted.local(T_loop);
    const double d = delta.head<2>().norm();
    const double a = std::fabs(delta.z());
    if (d > options_.consistency_translation_m || a > options_.consistency_rotation_rad) {
      set_reason(row, "rejected: inconsistent with loop %lld->%lld (%.2f m, %.2f deg)",
                 static_cast<long long>(last_kept_->keyframe_id),
                 static_cast<long long>(last_kept_->submap_id), d, a / kDegree);
      return;
    }
  }
  row->accepted = 1;
  set_reason(row, "accepted: score %.3f >= %.3f", m.score, options_.min_score);
  accepted_.insert({keyframe_id_, submap.id});
  last_kept_ = KeptLoop{keyframe_id_, submap.id, correction};
}

std::vector<avm_loop_candidate> LoopDetector::detect(int64_t keyframe_id,
                                                     const avm_point_cloud_view& points,
                                                     const avm_pose& T_map_keyframe) {
  require_matcher("detect");
  const std::string what = who_ + ": detect keyframe " + std::to_string(keyframe_id) + ": ";
  Pose2 T_map_k;
  if (!planar_of(T_map_keyframe, &T_map_k)) {
    throw sdk::invalid_argument(what +
                                "T_map_keyframe is not finite or its quaternion is not "
                                "unit");
  }
  keyframe_id_ = keyframe_id;
  keyframe_points_.clear();
  for (size_t i = 0; i < points.count; ++i) {
    const avm_point& p = points.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      throw sdk::invalid_argument(what + "point " + std::to_string(i) + " is not finite");
    }
    if (p.class_id != 0 && p.class_id != 255) {
      keyframe_points_.push_back(p);
    }
  }

  std::vector<avm_loop_candidate> rows;
  double keyframe_prescore = -1.0;
  if (options_.prequalify) {
    keyframe_prescore =
        prescore_of(count_classes(keyframe_points_.data(), keyframe_points_.size()));
    if (keyframe_prescore < options_.min_prescore) {
      avm_loop_candidate row = empty_row(keyframe_id, -1);
      row.keyframe_prescore = keyframe_prescore;
      set_reason(&row, "rejected: keyframe prescore %.3f < %.3f", keyframe_prescore,
                 options_.min_prescore);
      rows.push_back(row);
      return rows;
    }
  }

  int matched = 0;
  for (const SubmapHit& hit : store_.within(T_map_k.translation(), options_.search_radius_m,
                                            options_.exclude_recent_submaps)) {
    if (matched == options_.max_candidates) {
      break;
    }
    const Submap& submap = *hit.submap;
    avm_loop_candidate row = empty_row(keyframe_id, submap.id);
    row.distance_m = hit.distance_m;
    row.keyframe_prescore = keyframe_prescore;
    row.T_submap_keyframe = to_avm_pose(compose(submap.T_map_submap.inverse(), T_map_k), 0.0);
    if (options_.prequalify) {
      row.submap_prescore = prescore_of(submap.class_counts);
      if (row.submap_prescore < options_.min_prescore) {
        set_reason(&row, "rejected: submap prescore %.3f < %.3f", row.submap_prescore,
                   options_.min_prescore);
        rows.push_back(row);
        continue;
      }
    }
    if (accepted_.count({keyframe_id, submap.id}) != 0) {
      set_reason(&row, "rejected: already accepted");
      rows.push_back(row);
      continue;
    }
    ++matched;
    match(submap, T_map_k, &row);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace avm::loops
