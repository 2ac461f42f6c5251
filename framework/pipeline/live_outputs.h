// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The run's live outputs over DDS (docs/dds.md): turns the pipeline's frames and the Mapper's
// state into the publisher's samples (framework/dds/publisher.h), which a thread of the
// publisher writes. Nothing here waits on DDS.
//   - every frame with a pose (tracked, or predicted without tracking): T_odom_base with the
//     fusion mode's covariance at that stamp, T_map_odom from the newest optimization, and
//     the twist in base_link — the fusion mode's pre-integrated motion since the previous
//     frame over the interval, with its covariance over the interval squared (parts the mode
//     does not observe, modes that cannot pre-integrate and intervals a mode refuses get
//     kUnobservedVariance: a live output never fails the run);
//   - the status after every frame (the publisher writes it on change and at 1 Hz);
//   - the global map after each optimization, built on the mapping thread from the frozen
//     submaps in `map`, de-duplicated by a per-class voxel filter (the submaps overlap).
#ifndef AVM_FRAMEWORK_PIPELINE_LIVE_OUTPUTS_H_
#define AVM_FRAMEWORK_PIPELINE_LIVE_OUTPUTS_H_

#include <Eigen/Geometry>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "avm/sdk/estimation_families.h"
#include "framework/dds/publisher.h"
#include "framework/mapping/mapper.h"
#include "framework/runtime/initialization_gate.h"

namespace avm::pipeline {

class LiveOutputs {
 public:
  // Borrowed: all three outlive this. `map_voxel_m`: the de-duplication voxel of the map cloud.
  LiveOutputs(dds::Publisher* publisher, const sdk::FusionMode* fusion,
              const runtime::InitializationGate* gate, double map_voxel_m);

  // Pipeline thread.
  // `covariance`: the fusion mode's at the stamp (TrackedFrame::covariance, or the
  // prediction's).
  void on_pose(int64_t stamp_ns, const Eigen::Isometry3d& T_odom_base,
               const avm_covariance& covariance, bool matched);
  void on_unposed_frame(int64_t stamp_ns);  // a frame before initialization
  void on_finished(int64_t stamp_ns);
  // The thread that runs the Mapper (MappingStage::Observer).
  void on_mapping(const mapping::Mapper& mapper, int64_t stamp_ns);

 private:
  dds::Vector6d twist(int64_t stamp_ns, dds::Covariance* covariance) const;
  void send_status(int64_t stamp_ns, const char* tracking_state);

  dds::Publisher* publisher_;
  const sdk::FusionMode* fusion_;
  const runtime::InitializationGate* gate_;
  double map_voxel_m_;
  std::optional<int64_t> previous_stamp_ns_;
  bool preintegration_supported_ = true;
  uint32_t frames_ = 0;

  // Written by on_mapping(), read by the pipeline thread.
  mutable std::mutex mapping_mutex_;
  Eigen::Isometry3d T_map_odom_ = Eigen::Isometry3d::Identity();
  mapping::MappingStats mapping_stats_;
  int64_t last_optimization_stamp_ns_ = 0;
  double last_optimization_s_ = 0.0;
  double solve_time_total_s_ = 0.0;
  int64_t optimizations_published_ = 0;  // mapping thread only
};

}  // namespace avm::pipeline

#endif  // AVM_FRAMEWORK_PIPELINE_LIVE_OUTPUTS_H_
