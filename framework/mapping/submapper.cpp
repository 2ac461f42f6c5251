// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/mapping/submapper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "framework/frontend/tracker.h"

namespace avm::mapping {

std::vector<std::string> validate(const SubMapperOptions& o) {
  std::vector<std::string> problems;
  if (o.keyframes_per_submap < 2 || o.keyframes_per_submap > 100000) {
    problems.push_back("backend.submap.keyframes_per_submap: expected 2 to 100000, got " +
                       std::to_string(o.keyframes_per_submap));
  }
  if (!(o.next_submap_at > 0.0 && o.next_submap_at <= 1.0)) {
    problems.push_back("backend.submap.next_submap_at: expected a fraction in (0, 1]");
  }
  if (!(o.voxel_m >= 0.0 && o.voxel_m <= 1.0)) {
    problems.push_back("backend.submap.voxel_m: expected 0 to 1 m (0 = off)");
  }
  if (o.max_iterations < 1) {
    problems.push_back("backend.pose_graph.max_iterations: expected ≥ 1");
  }
  return problems;
}

SubMapper::SubMapper(const SubMapperOptions& options) : options_(options) {
  throw_if_invalid(validate(options));
  next_at_ = std::clamp(
      static_cast<int>(std::lround(options.keyframes_per_submap * options.next_submap_at)), 1,
      options.keyframes_per_submap);
}

std::vector<int64_t> SubMapper::insert(const MappingKeyframe& keyframe) {
  if (last_keyframe_id_ && keyframe.id <= *last_keyframe_id_) {
    throw std::invalid_argument("submapper: keyframe " + std::to_string(keyframe.id) +
                                " is not after keyframe " + std::to_string(*last_keyframe_id_));
  }
  if (last_keyframe_id_ && !keyframe.tracking) {
    throw std::invalid_argument("submapper: keyframe " + std::to_string(keyframe.id) +
                                " has no tracking constraint from keyframe " +
                                std::to_string(*last_keyframe_id_));
  }
  last_keyframe_id_ = keyframe.id;
  if (live_.empty()) {
    live_.push_back({next_submap_id_++, {}});
  }
  std::vector<int64_t> into;
  for (LiveSubmap& submap : live_) {
    submap.keyframe_ids.push_back(keyframe.id);
    into.push_back(submap.id);
  }
  keyframes_.emplace(keyframe.id, keyframe);
  const auto full = static_cast<size_t>(options_.keyframes_per_submap);
  if (live_.front().keyframe_ids.size() >= full) {
    freeze(live_.front());
    live_.pop_front();
  }
  // The next submap starts once the current one holds next_at keyframes; it receives the
  // keyframes after this one.
  if (live_.size() == 1 && live_.front().keyframe_ids.size() >= static_cast<size_t>(next_at_) &&
      next_at_ < options_.keyframes_per_submap) {
    live_.push_back({next_submap_id_++, {}});
  }
  drop_unused_keyframes();
  return into;
}

void SubMapper::finish() {
  if (!live_.empty() && !live_.front().keyframe_ids.empty()) {
    freeze(live_.front());
  }
  live_.clear();
  drop_unused_keyframes();
}

std::vector<FinishedSubmap> SubMapper::take_finished() {
  std::vector<FinishedSubmap> out;
  out.swap(finished_);
  return out;
}

void SubMapper::freeze(const LiveSubmap& submap) {
  FinishedSubmap out;
  out.id = submap.id;
  out.keyframe_ids = submap.keyframe_ids;

  // Local optimization over the submap's keyframes.
  backend::PoseGraph2d graph;
  for (const int64_t id : submap.keyframe_ids) {
    graph.add_node(id, keyframes_.at(id).T_odom_keyframe);
  }
  graph.set_fixed(submap.keyframe_ids.front());
  std::vector<Eigen::Matrix3d> link_covariance(submap.keyframe_ids.size(), Eigen::Matrix3d::Zero());
  for (size_t i = 1; i < submap.keyframe_ids.size(); ++i) {
    const MappingKeyframe& kf = keyframes_.at(submap.keyframe_ids[i]);
    const int64_t from = submap.keyframe_ids[i - 1];
    Eigen::Matrix3d information = tracking_information(kf, options_.kinematic_constraints);
    graph.add_edge({from, kf.id, kf.tracking->T_from_to, information, {}});
    if (options_.kinematic_constraints && kf.kinematic) {
      graph.add_edge({from, kf.id, kf.kinematic->T_from_to, kf.kinematic->information, {}});
      information += kf.kinematic->information;
    }
    link_covariance[i] = information.inverse();
  }
  backend::SolveOptions solve;
  solve.max_iterations = options_.max_iterations;
  const backend::SolveReport report = graph.solve(solve);
  out.local_initial_chi2 = report.initial_chi2;
  out.local_final_chi2 = report.final_chi2;

  // Point-cloud correction: every keyframe's points into the submap frame, once.
  const Pose2d T_odom_submap = graph.pose(submap.keyframe_ids.front());
  std::vector<avm_point> merged;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < submap.keyframe_ids.size(); ++i) {
    const int64_t id = submap.keyframe_ids[i];
    const Pose2d T_submap_kf = backend::compose(backend::inverse(T_odom_submap), graph.pose(id));
    if (i > 0) {
      const Pose2d link = backend::compose(backend::inverse(graph.pose(submap.keyframe_ids[i - 1])),
                                           graph.pose(id));
      covariance = compose_covariance(covariance, link, link_covariance[i]);
    }
    out.T_submap_keyframe.push_back(T_submap_kf);
    out.insertion_information.push_back(information_of(covariance));
    append_transformed(keyframes_.at(id).points, T_submap_kf, &merged);
  }
  out.points = frontend::voxel_filter(merged.data(), merged.size(), options_.voxel_m);
  finished_.push_back(std::move(out));
  ++finished_count_;
}

void SubMapper::drop_unused_keyframes() {
  const int64_t oldest = live_.empty() || live_.front().keyframe_ids.empty()
                             ? (last_keyframe_id_ ? *last_keyframe_id_ + 1 : 0)
                             : live_.front().keyframe_ids.front();
  keyframes_.erase(keyframes_.begin(), keyframes_.lower_bound(oldest));
}

}  // namespace avm::mapping
