// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/pipeline/live_outputs.h"

#include <cmath>
#include <vector>

#include "framework/frontend/tracker.h"
#include "framework/rig/sdk_rig.h"
#include "framework/mapping/constraints.h"
#include "framework/runtime/sensor_event.h"

namespace avm::pipeline {
namespace {

dds::Matrix6d matrix_of(const avm_covariance& c) {
  dds::Matrix6d m;
  for (int r = 0; r < 6; ++r) {
    for (int k = 0; k < 6; ++k) m(r, k) = c.m[6 * r + k];
  }
  return m;
}

dds::Covariance all_unobserved() {
  return dds::fill_unobserved(dds::Matrix6d::Zero());
}

}  // namespace

LiveOutputs::LiveOutputs(dds::Publisher* publisher, const sdk::FusionMode* fusion,
                         const runtime::InitializationGate* gate, double map_voxel_m)
    : publisher_(publisher), fusion_(fusion), gate_(gate), map_voxel_m_(map_voxel_m) {}

dds::Vector6d LiveOutputs::twist(int64_t stamp_ns, dds::Covariance* covariance) const {
  *covariance = all_unobserved();
  if (!previous_stamp_ns_ || !preintegration_supported_) {
    return dds::Vector6d::Zero();
  }
  const avm_preintegration p = fusion_->preintegrate(*previous_stamp_ns_, stamp_ns);
  const double dt = static_cast<double>(stamp_ns - *previous_stamp_ns_) * 1e-9;
  const Eigen::Isometry3d T = rig::from_avm_pose(p.T_from_to);
  const Eigen::AngleAxisd rotation(T.linear());
  dds::Vector6d v;
  v << T.translation() / dt, rotation.axis() * rotation.angle() / dt;
  dds::Matrix6d c = matrix_of(p.covariance) / (dt * dt);
  // Parts the sensors did not measure carry a variance nobody may use.
  if ((p.observed & AVM_PREINTEGRATION_TRANSLATION) == 0) c.topLeftCorner<3, 3>().setZero();
  if ((p.observed & AVM_PREINTEGRATION_ROTATION) == 0) c.bottomRightCorner<3, 3>().setZero();
  *covariance = dds::fill_unobserved(c);
  return v;
}

void LiveOutputs::on_pose(int64_t stamp_ns, const Eigen::Isometry3d& T_odom_base,
                          const avm_covariance& covariance, bool matched) {
  dds::FrameSample s;
  s.stamp_ns = stamp_ns;
  s.T_odom_base = T_odom_base;
  s.pose_covariance = dds::ros_pose_covariance(matrix_of(covariance), T_odom_base.linear());
  try {
    s.twist = twist(stamp_ns, &s.twist_covariance);
  } catch (const sdk::Error& e) {
    // A mode that cannot pre-integrate, or not this interval: the twist stays unobserved. A
    // live output never fails the run.
    if (e.status() == AVM_ERROR_UNSUPPORTED) preintegration_supported_ = false;
    s.twist = dds::Vector6d::Zero();
    s.twist_covariance = all_unobserved();
  }
  {
    const std::lock_guard<std::mutex> lock(mapping_mutex_);
    s.T_map_odom = T_map_odom_;
  }
  previous_stamp_ns_ = stamp_ns;
  ++frames_;
  publisher_->publish_frame(s);
  send_status(stamp_ns, matched ? "tracking" : "predicting");
}

void LiveOutputs::on_unposed_frame(int64_t stamp_ns) { send_status(stamp_ns, "waiting"); }

void LiveOutputs::on_finished(int64_t stamp_ns) { send_status(stamp_ns, "finished"); }

void LiveOutputs::send_status(int64_t stamp_ns, const char* tracking_state) {
  dds::StatusSample s;
  s.stamp_ns = stamp_ns;
  s.initialized = gate_ != nullptr && gate_->initialized();
  s.waiting_for =
      gate_ != nullptr && !s.initialized ? runtime::sensor_mask_names(gate_->missing_sensors()) : "";
  s.fusion_mode = gate_ != nullptr ? gate_->fusion_mode() : "";
  s.tracking_state = tracking_state;
  s.frames = frames_;
  {
    const std::lock_guard<std::mutex> lock(mapping_mutex_);
    s.keyframes = static_cast<uint32_t>(mapping_stats_.keyframes);
    s.submaps = static_cast<uint32_t>(mapping_stats_.submaps);
    s.loops = static_cast<uint32_t>(mapping_stats_.loops);
    s.optimizations = static_cast<uint32_t>(mapping_stats_.optimizations);
    s.last_optimization_stamp_ns = last_optimization_stamp_ns_;
    s.last_optimization_s = last_optimization_s_;
  }
  publisher_->publish_status(s);
}

void LiveOutputs::on_mapping(const mapping::Mapper& mapper, int64_t stamp_ns) {
  const mapping::MappingStats stats = mapper.stats();
  const double total_s = mapper.global().summary().total_time_s;
  {
    const std::lock_guard<std::mutex> lock(mapping_mutex_);
    if (stats.optimizations > mapping_stats_.optimizations) {
      last_optimization_stamp_ns_ = stamp_ns;
      last_optimization_s_ = total_s - solve_time_total_s_;
      solve_time_total_s_ = total_s;
    }
    mapping_stats_ = stats;
    T_map_odom_ = mapping::isometry_of(mapper.T_map_odom());
  }
  if (stats.optimizations == optimizations_published_) {
    return;
  }
  optimizations_published_ = stats.optimizations;
  std::vector<avm_point> in_map;
  for (const auto& [id, submap] : mapper.global().submaps()) {
    mapping::append_transformed(submap.points, mapper.global().T_map_submap(id), &in_map);
  }
  const std::vector<avm_point> merged =
      map_voxel_m_ > 0.0 ? frontend::voxel_filter(in_map.data(), in_map.size(), map_voxel_m_)
                         : in_map;
  dds::MapCloud cloud;
  cloud.stamp_ns = stamp_ns;
  cloud.points.reserve(merged.size());
  for (const avm_point& p : merged) {
    cloud.points.push_back({p.x, p.y, p.z, p.class_id});
  }
  publisher_->publish_map(std::move(cloud));
}

}  // namespace avm::pipeline
