// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/config.h"

#include "framework/config/param_conversion.h"

namespace avm::config {

std::vector<SemanticClass> default_classes() {
  // SPQ rarity weights (docs/loops.md): lane and slot lines are everywhere in a garage and
  // carry little place evidence; zebras and arrows are rare.
  return {{0, "background", 0.0},     {1, "lane_line", 0.1}, {2, "parking_slot_line", 0.1},
          {3, "zebra_crossing", 1.0}, {4, "arrow", 1.0},     {5, "other_paint", 0.5}};
}

const char* run_mode_name(RunMode mode) {
  return mode == RunMode::kRealtime ? "realtime" : "offline";
}

const char* pose_graph_mode_name(PoseGraphMode mode) {
  return mode == PoseGraphMode::kSe3 ? "se3" : "se2";
}

const char* loop_loss_name(LoopLoss loss) {
  switch (loss) {
    case LoopLoss::kNone:
      return "none";
    case LoopLoss::kHuber:
      return "huber";
    case LoopLoss::kCauchy:
      break;
  }
  return "cauchy";
}

bool operator==(const PluginSlot& a, const PluginSlot& b) {
  return a.plugin == b.plugin && same_params(a.params, b.params);
}

bool operator==(const RigSelection& a, const RigSelection& b) {
  if (a.file != b.file || a.overrides.size() != b.overrides.size()) {
    return false;
  }
  for (size_t i = 0; i < a.overrides.size(); ++i) {
    if (a.overrides[i].path != b.overrides[i].path ||
        !same_content(a.overrides[i].value, b.overrides[i].value)) {
      return false;
    }
  }
  return true;
}

bool operator==(const InitOptions& a, const InitOptions& b) { return a.timeout_s == b.timeout_s; }

bool operator==(const RuntimeOptions& a, const RuntimeOptions& b) {
  return a.mode == b.mode && a.strict == b.strict && a.reorder_window_s == b.reorder_window_s &&
         a.realtime_rate == b.realtime_rate;
}

bool operator==(const KeyframeOptions& a, const KeyframeOptions& b) {
  return a.min_difference == b.min_difference && a.cell_size_m == b.cell_size_m &&
         a.min_points == b.min_points && a.max_translation_m == b.max_translation_m &&
         a.max_rotation_deg == b.max_rotation_deg && a.max_interval_s == b.max_interval_s;
}

bool operator==(const TrackingOptions& a, const TrackingOptions& b) {
  return a.local_map_keyframes == b.local_map_keyframes &&
         a.min_match_points == b.min_match_points && a.voxel_m == b.voxel_m &&
         a.match_gate == b.match_gate && a.match_covariance_scale == b.match_covariance_scale;
}

bool operator==(const ExtractionOptions& a, const ExtractionOptions& b) {
  return a.pixel_stride == b.pixel_stride && a.max_points == b.max_points &&
         a.skip_flare_pixels == b.skip_flare_pixels;
}

bool operator==(const FrontendOptions& a, const FrontendOptions& b) {
  return a.stitcher == b.stitcher && a.flare_remover == b.flare_remover &&
         a.segmenter == b.segmenter && a.matcher == b.matcher &&
         a.perception_cache == b.perception_cache && a.keyframe == b.keyframe &&
         a.tracking == b.tracking && a.extraction == b.extraction;
}

bool operator==(const SubmapOptions& a, const SubmapOptions& b) {
  return a.keyframes_per_submap == b.keyframes_per_submap && a.next_submap_at == b.next_submap_at &&
         a.voxel_m == b.voxel_m;
}

bool operator==(const PoseGraphOptions& a, const PoseGraphOptions& b) {
  return a.mode == b.mode && a.max_iterations == b.max_iterations && a.loop_loss == b.loop_loss &&
         a.loop_loss_scale == b.loop_loss_scale;
}

bool operator==(const BackendOptions& a, const BackendOptions& b) {
  return a.enabled == b.enabled && a.kinematic_constraints == b.kinematic_constraints &&
         a.loop_detector == b.loop_detector && a.loop_query_keyframes == b.loop_query_keyframes &&
         a.submap == b.submap && a.pose_graph == b.pose_graph;
}

bool operator==(const DdsOptions& a, const DdsOptions& b) {
  return a.enabled == b.enabled && a.domain_id == b.domain_id && a.topic_prefix == b.topic_prefix &&
         a.peers == b.peers && a.publish_odom_tf == b.publish_odom_tf &&
         a.deadline_s == b.deadline_s && a.queue_capacity == b.queue_capacity &&
         a.wait_for_subscribers == b.wait_for_subscribers && a.wait_timeout_s == b.wait_timeout_s &&
         a.linger_s == b.linger_s;
}

bool operator==(const OutputOptions& a, const OutputOptions& b) {
  return a.run_dir == b.run_dir && a.save_label_images_every == b.save_label_images_every &&
         a.save_mapping_input == b.save_mapping_input && a.save_perception == b.save_perception &&
         a.dds == b.dds;
}

bool operator==(const SemanticClass& a, const SemanticClass& b) {
  return a.id == b.id && a.name == b.name && a.spq_weight == b.spq_weight;
}

bool operator==(const Config& a, const Config& b) {
  return a.config_version == b.config_version && a.seed == b.seed &&
         a.plugin_dirs == b.plugin_dirs && a.rig == b.rig && a.source == b.source &&
         a.init == b.init && a.runtime == b.runtime && a.fusion == b.fusion &&
         a.frontend == b.frontend && a.backend == b.backend && a.output == b.output &&
         a.classes == b.classes;
}

}  // namespace avm::config
