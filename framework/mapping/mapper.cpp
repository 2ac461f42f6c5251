// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/mapping/mapper.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "framework/frontend/tracker.h"
#include "framework/rig/sdk_rig.h"

namespace avm::mapping {

namespace {

avm_pose avm_pose_of(const Pose2d& T) { return rig::to_avm_pose(isometry_of(T)); }

}  // namespace

Mapper::Mapper(const MapperOptions& options, sdk::LoopDetector* detector)
    : submapper_(options.submap),
      global_(options.global),
      detector_(detector),
      loop_query_keyframes_(options.loop_query_keyframes),
      query_voxel_m_(options.submap.voxel_m) {
  if (options.loop_query_keyframes < 1) {
    throw std::invalid_argument("backend.loop_query_keyframes: expected >= 1, got " +
                                std::to_string(options.loop_query_keyframes));
  }
}

void Mapper::add_keyframe(const MappingKeyframe& keyframe) {
  if (finished_) {
    throw std::invalid_argument("mapper: keyframe " + std::to_string(keyframe.id) +
                                " after the end of the data");
  }
  global_.add_keyframe(keyframe);
  submapper_.insert(keyframe);
  keyframe_by_stamp_[keyframe.stamp_ns] = keyframe.id;
  ++keyframes_;
  absorb_finished();
  if (detector_ != nullptr) {
    detect_loops(keyframe);
  }
}

void Mapper::optimize() {
  global_.optimize();
  if (detector_ == nullptr || global_.submaps().empty()) {
    return;
  }
  std::vector<int64_t> ids;
  std::vector<avm_pose> poses;
  for (const auto& entry : global_.submaps()) {
    ids.push_back(entry.first);
    poses.push_back(avm_pose_of(global_.T_map_submap(entry.first)));
  }
  detector_->update_poses(ids, poses);
}

std::vector<avm_point> Mapper::loop_query(const MappingKeyframe& keyframe) {
  query_.push_back({keyframe.id, keyframe.T_odom_keyframe, keyframe.points});
  while (static_cast<int>(query_.size()) > loop_query_keyframes_) query_.pop_front();
  if (loop_query_keyframes_ == 1) return keyframe.points;
  const Pose2d T_keyframe_odom = backend::inverse(keyframe.T_odom_keyframe);
  std::vector<avm_point> merged;
  for (const QueryKeyframe& q : query_) {
    append_transformed(q.points, backend::compose(T_keyframe_odom, q.T_odom_keyframe), &merged);
  }
  return frontend::voxel_filter(merged.data(), merged.size(), query_voxel_m_);
}

bool Mapper::shares_query_keyframes(const FinishedSubmap& submap) const {
  for (const QueryKeyframe& q : query_) {
    if (std::binary_search(submap.keyframe_ids.begin(), submap.keyframe_ids.end(), q.id)) {
      return true;
    }
  }
  return false;
}

void Mapper::detect_loops(const MappingKeyframe& keyframe) {
  const std::vector<avm_point> query = loop_query(keyframe);
  if (global_.submaps().empty()) {
    return;
  }
  const avm_point_cloud_view points{keyframe.stamp_ns, query.data(), query.size()};
  const std::vector<avm_loop_candidate> rows =
      detector_->detect(keyframe.id, points, avm_pose_of(global_.T_map_keyframe(keyframe.id)));
  bool accepted = false;
  for (avm_loop_candidate row : rows) {
    if (row.accepted != 0 &&
        (row.keyframe_id != keyframe.id || global_.submaps().count(row.submap_id) == 0)) {
      throw std::invalid_argument("loop detector: accepted a loop keyframe " +
                                  std::to_string(row.keyframe_id) + " → submap " +
                                  std::to_string(row.submap_id) + " for keyframe " +
                                  std::to_string(keyframe.id) + " (unknown submap or keyframe)");
    }
    if (row.accepted != 0 && shares_query_keyframes(global_.submaps().at(row.submap_id))) {
      // The query holds some of the submap's own keyframes: the match is partly the submap
      // against itself, odometry and not a loop (the detector excluded too few recent
      // submaps for backend.loop_query_keyframes).
      row.accepted = 0;
      std::snprintf(row.reason, sizeof row.reason,
                    "rejected by the mapper: submap %lld holds keyframes of the query",
                    static_cast<long long>(row.submap_id));
    }
    loop_rows_.push_back({keyframe.stamp_ns, row});
    if (row.accepted == 0) {
      continue;
    }
    LoopConstraint loop;
    loop.keyframe_id = row.keyframe_id;
    loop.submap_id = row.submap_id;
    loop.T_submap_keyframe = planar_pose(rig::from_avm_pose(row.T_submap_keyframe));
    loop.information = information_of(rig::planar_covariance(row.covariance));
    global_.add_loop(loop);
    accepted = true;
  }
  if (accepted) {
    optimize();
  }
}

void Mapper::finish() {
  if (finished_) {
    return;
  }
  finished_ = true;
  submapper_.finish();
  absorb_finished();
}

void Mapper::absorb_finished() {
  std::vector<FinishedSubmap> finished = submapper_.take_finished();
  if (finished.empty()) {
    return;
  }
  for (FinishedSubmap& submap : finished) {
    const int64_t id = submap.id;
    global_.add_submap(std::move(submap));
    if (detector_ != nullptr) {
      const std::vector<avm_point>& p = global_.submaps().at(id).points;
      detector_->add_submap(id, avm_point_cloud_view{0, p.data(), p.size()},
                            avm_pose_of(global_.T_map_submap(id)));
    }
  }
  optimize();
}

Pose2d Mapper::corrected(int64_t stamp_ns, const Pose2d& T_odom_base) const {
  if (keyframe_by_stamp_.empty()) {
    return T_odom_base;
  }
  auto it = keyframe_by_stamp_.upper_bound(stamp_ns);
  if (it != keyframe_by_stamp_.begin()) {
    --it;
  }
  const int64_t id = it->second;
  const Pose2d T_map_odom_at_kf =
      backend::compose(global_.T_map_keyframe(id), backend::inverse(global_.T_odom_keyframe(id)));
  return backend::compose(T_map_odom_at_kf, T_odom_base);
}

MappingStats Mapper::stats() const {
  MappingStats s;
  s.keyframes = keyframes_;
  s.submaps = static_cast<int64_t>(global_.submaps().size());
  s.optimizations = global_.summary().optimizations;
  s.loops = global_.loops();
  s.loop_candidates = static_cast<int64_t>(loop_rows_.size());
  s.final_chi2 = global_.summary().last_final_chi2;
  return s;
}

}  // namespace avm::mapping
