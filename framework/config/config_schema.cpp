// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/config_schema.h"

#include <string>

#include "framework/config/config.h"
#include "framework/config/scalar_syntax.h"

namespace avm::config {
namespace {

using sdk::ParamSpec;

std::string classes_yaml(const std::vector<SemanticClass>& classes) {
  std::string text = "[";
  for (size_t i = 0; i < classes.size(); ++i) {
    text += std::string(i ? ", " : "") + "{id: " + std::to_string(classes[i].id) +
            ", name: " + format_yaml_string(classes[i].name, true) +
            ", spq_weight: " + format_yaml_double(classes[i].spq_weight) + "}";
  }
  return text + "]";
}

Field build() {
  const Config d;
  const RuntimeOptions& rt = d.runtime;
  const KeyframeOptions& kf = d.frontend.keyframe;
  const TrackingOptions& tr = d.frontend.tracking;
  const ExtractionOptions& ex = d.frontend.extraction;
  const SubmapOptions& sm = d.backend.submap;
  const PoseGraphOptions& pg = d.backend.pose_graph;
  const OutputOptions& out = d.output;
  const SemanticClass default_class;

  Field run_dir = value_field(ParamSpec::Path(
      "run_dir", out.run_dir, "the run directory (relative to the working folder)"));
  run_dir.path_base = PathBase::kWorkingDirectory;
  Field perception_cache = value_field(ParamSpec::Path(
      "perception_cache", d.frontend.perception_cache,
      "replay this perception.avmpc (a run's, with output.save_perception) instead of "
      "perceiving images; the source must stream none. \"\" = perceive (relative to the "
      "working folder)"));
  perception_cache.path_base = PathBase::kWorkingDirectory;

  return section_field(
      "", "a run configuration",
      {
          value_field(ParamSpec::Int("config_version", kConfigVersion, "",
                                     "version of this file's schema; this build reads 1")
                          .range(kConfigVersion, kConfigVersion),
                      Presence::kRequired),
          value_field(ParamSpec::Int("seed", d.seed, "",
                                     "all randomness is keyed by (seed, stream, frame, index)")
                          .range(0, 9007199254740992.0)),
          path_list_field("plugin_dirs",
                          "plugin folders searched after --plugin-dir, before AVM_PLUGIN_PATH",
                          PathBase::kFile),
          section_field(
              "rig", "the vehicle's sensors and BEV geometry",
              {value_field(ParamSpec::Path("file", d.rig.file,
                                           "the rig file; \"\" = the rig the source provides")),
               free_map_field("overrides",
                              "single rig keys changed for this run, e.g. "
                              "cameras.front.params.fx: 401.0")}),
          plugin_slot_field("source", AVM_FAMILY_SOURCE,
                            "where sensor data comes from (simulator, dataset reader)"),
          section_field("init", "start-up",
                        {value_field(ParamSpec::Double("timeout_s", d.init.timeout_s, "s",
                                                       "data time after the first image within "
                                                       "which every required sensor must speak")
                                         .range(0.1, 3600.0))}),
          section_field(
              "runtime", "scheduling",
              {value_field(ParamSpec::Enum("mode", run_mode_name(rt.mode), {"offline", "realtime"},
                                           "offline: as fast as possible in data time; "
                                           "realtime: paced by the steady clock")),
               value_field(ParamSpec::Bool("strict", rt.strict,
                                           "a dropped or out-of-order message fails the run "
                                           "instead of a warning")),
               value_field(ParamSpec::Double("reorder_window_s", rt.reorder_window_s, "s",
                                             "how long messages wait to be put in time order")
                               .range(0.0, 10.0)),
               value_field(ParamSpec::Double("realtime_rate", rt.realtime_rate, "",
                                             "realtime mode: playback speed (2 = twice real "
                                             "time)")
                               .range(0.01, 100.0))}),
          plugin_slot_field("fusion", AVM_FAMILY_FUSION_MODE,
                            "the sensors that drive odometry (IMU, wheels or both)"),
          section_field(
              "frontend", "VIWFusion front-end",
              {plugin_slot_field("stitcher", AVM_FAMILY_STITCHER, "fisheye images to the BEV"),
               plugin_slot_field("flare_remover", AVM_FAMILY_FLARE_REMOVER,
                                 "removes light flare from the BEV"),
               plugin_slot_field("segmenter", AVM_FAMILY_SEGMENTER, "BEV to class labels"),
               plugin_slot_field("matcher", AVM_FAMILY_MATCHER,
                                 "frame-to-submap registration of semantic points"),
               perception_cache,
               section_field(
                   "keyframe",
                   "keyframe filter: new marking cells beyond min_difference, or a fallback",
                   {value_field(ParamSpec::Double("min_difference", kf.min_difference, "",
                                                  "fraction of the frame's class-aware cells "
                                                  "the last keyframe does not contain")
                                    .range(0.0, 0.999)),
                    value_field(ParamSpec::Double("cell_size_m", kf.cell_size_m, "m",
                                                  "class-aware occupancy cell")
                                    .range(0.01, 10.0)),
                    value_field(ParamSpec::Int("min_points", kf.min_points, "",
                                               "fewer semantic points: compare BEV footprints")
                                    .range(0, 10000000)),
                    value_field(ParamSpec::Double("max_translation_m", kf.max_translation_m, "m",
                                                  "fallback: travel since the last keyframe")
                                    .range(0.01, 1000.0)),
                    value_field(ParamSpec::Double("max_rotation_deg", kf.max_rotation_deg, "deg",
                                                  "fallback: turning since the last keyframe")
                                    .range(0.0, 180.0)),
                    value_field(ParamSpec::Double("max_interval_s", kf.max_interval_s, "s",
                                                  "fallback: data time since the last keyframe; "
                                                  "0 = off")
                                    .range(0.0, 3600.0))}),
               section_field(
                   "tracking", "tracking in odom: prediction refined by the matcher",
                   {value_field(ParamSpec::Int("local_map_keyframes", tr.local_map_keyframes, "",
                                               "recent keyframes the matcher registers against")
                                    .range(1, 1000)),
                    value_field(ParamSpec::Int("min_match_points", tr.min_match_points, "",
                                               "fewer points in a frame: the prediction stands")
                                    .range(3, 10000000)),
                    value_field(ParamSpec::Double("voxel_m", tr.voxel_m, "m",
                                                  "per-class voxel filter of frame and local "
                                                  "map; 0 = off")
                                    .range(0.0, 1.0)),
                    value_field(ParamSpec::Double("match_gate", tr.match_gate, "",
                                                  "squared Mahalanobis distance of a match from "
                                                  "the prediction beyond which its covariance "
                                                  "is inflated by d²/gate; 0 = off")
                                    .range(0.0, 1e12)),
                    value_field(ParamSpec::Double("match_covariance_scale",
                                                  tr.match_covariance_scale, "",
                                                  "factor on the matcher's covariance before "
                                                  "the gate, the correction and the keyframe "
                                                  "edge (frame-to-map calibration)")
                                    .range(1e-3, 1e6))}),
               section_field("extraction", "semantic points from the labelled BEV (paper Eq. 3, 4)",
                             {value_field(ParamSpec::Int("pixel_stride", ex.pixel_stride, "px",
                                                         "use every n-th BEV pixel in u and v")
                                              .range(1, 64)),
                              value_field(ParamSpec::Int("max_points", ex.max_points, "",
                                                         "per frame; thinned evenly beyond it")
                                              .range(1, 10000000)),
                              value_field(ParamSpec::Bool("skip_flare_pixels", ex.skip_flare_pixels,
                                                          "pixels the flare remover marks give "
                                                          "no point"))})}),
          section_field(
              "backend", "mapping back-end",
              {value_field(ParamSpec::Bool("enabled", d.backend.enabled,
                                           "submaps and the global map from the tracked "
                                           "keyframes (needs tracking)")),
               value_field(ParamSpec::Bool("kinematic_constraints", d.backend.kinematic_constraints,
                                           "keyframe-keyframe edges from the fusion mode's "
                                           "pre-integration (the paper's Add.)")),
               plugin_slot_field("loop_detector", AVM_FAMILY_LOOP_DETECTOR,
                                 "loop closure between submaps (ordinary or spq)"),
               value_field(ParamSpec::Int("loop_query_keyframes", d.backend.loop_query_keyframes,
                                          "",
                                          "keyframes whose points form a keyframe's loop "
                                          "query (itself and those before it); 1 = itself")
                               .range(1, 1000)),
               section_field(
                   "submap", "SubMapper",
                   {value_field(ParamSpec::Int("keyframes_per_submap", sm.keyframes_per_submap, "",
                                               "keyframes inserted into one submap")
                                    .range(2, 100000)),
                    value_field(ParamSpec::Double("next_submap_at", sm.next_submap_at, "",
                                                  "fraction of a submap's keyframes after "
                                                  "which the next one starts (paper: 0.5)")
                                    .range(0.05, 1.0)),
                    value_field(ParamSpec::Double("voxel_m", sm.voxel_m, "m",
                                                  "per-class voxel filter of a frozen "
                                                  "submap's points; 0 = off")
                                    .range(0.0, 1.0))}),
               section_field(
                   "pose_graph", "global optimizer (Ceres)",
                   {value_field(ParamSpec::Enum("mode", pose_graph_mode_name(pg.mode),
                                                {"se2", "se3"},
                                                "se2: x, y, yaw (DESIGN §5); se3: full pose")),
                    value_field(ParamSpec::Int("max_iterations", pg.max_iterations, "",
                                               "solver iterations per optimization")
                                    .range(1, 100000)),
                    value_field(ParamSpec::Enum("loop_loss", loop_loss_name(pg.loop_loss),
                                                {"cauchy", "huber", "none"},
                                                "robust loss of the loop edges")),
                    value_field(ParamSpec::Double("loop_loss_scale", pg.loop_loss_scale, "",
                                                  "robust loss scale, in whitened "
                                                  "residual units")
                                    .range(1e-6, 1e6))})}),
          section_field(
              "output",
              "what the run writes",
              {run_dir,
               value_field(ParamSpec::Int("save_label_images_every", out.save_label_images_every,
                                          "", "every n-th keyframe's label image; 0 = none")
                               .range(0, 1000000000)),
               value_field(ParamSpec::Bool("save_mapping_input", out.save_mapping_input,
                                           "record the back-end's input (mapping_input.avmkf) "
                                           "for `avm-slam map` to replay")),
               value_field(ParamSpec::Bool("save_perception", out.save_perception,
                                           "record every perceived frame's semantic points "
                                           "(perception.avmpc) for frontend.perception_cache")),
               section_field(
                   "dds", "publishing over Cyclone DDS",
                   {value_field(ParamSpec::Bool("enabled", out.dds.enabled,
                                                "publish pose, odometry, tf, status and map")),
                    value_field(ParamSpec::Int("domain_id", out.dds.domain_id, "",
                                               "the DDS domain; -1 = $ROS_DOMAIN_ID when set, "
                                               "else 0")
                                    .range(-1, 232)),
                    value_field(ParamSpec::String("topic_prefix", out.dds.topic_prefix,
                                                  "topics rt/<prefix>/pose, odom, status, map "
                                                  "(tf: rt/tf); \"\" = none")),
                    value_field(ParamSpec::StringList("peers", out.dds.peers,
                                                      "unicast discovery peers; [] = Cyclone's "
                                                      "configuration ($CYCLONEDDS_URI, "
                                                      "multicast)")),
                    value_field(ParamSpec::Bool("publish_odom_tf", out.dds.publish_odom_tf,
                                                "odom → base_link on rt/tf besides map → odom")),
                    value_field(ParamSpec::Double("deadline_s", out.dds.deadline_s, "s",
                                                  "deadline QoS of pose and odometry: about "
                                                  "three frame periods")
                                    .range(0.001, 3600.0)),
                    value_field(ParamSpec::Int("queue_capacity", out.dds.queue_capacity, "",
                                               "frames waiting for the publishing thread; "
                                               "the oldest is dropped when full")
                                    .range(1, 100000)),
                    value_field(ParamSpec::Int("wait_for_subscribers", out.dds.wait_for_subscribers,
                                               "",
                                               "before the run, wait for this many pose "
                                               "subscribers")
                                    .range(0, 1000)),
                    value_field(ParamSpec::Double("wait_timeout_s", out.dds.wait_timeout_s, "s",
                                                  "longest wait for them; then the run starts "
                                                  "with a warning")
                                    .range(0.0, 3600.0)),
                    value_field(ParamSpec::Double("linger_s", out.dds.linger_s, "s",
                                                  "after the run, stay this long for late "
                                                  "subscribers (status and map are "
                                                  "transient-local)")
                                    .range(0.0, 3600.0))})}),
          records_field(
              "classes", "semantic classes (DESIGN §5); id 255 is reserved for ignore",
              {value_field(
                   ParamSpec::Int("id", 0, "", "label value in the LABEL8 images").range(0, 254),
                   Presence::kRequired),
               value_field(ParamSpec::String("name", "", "class name, e.g. lane_line"),
                           Presence::kRequired),
               value_field(ParamSpec::Double("spq_weight", default_class.spq_weight, "",
                                             "weight in the SPQ loop detector's scoring")
                               .range(0.0, 1000.0))},
              "name", {"id", "name"}, 1, classes_yaml(d.classes)),
      });
}

}  // namespace

const Field& config_schema() {
  static const Field schema = build();
  return schema;
}

}  // namespace avm::config
