// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The run configuration as plain data (DESIGN.md §4), one options struct per module. Filled
// by load_config (config_loader.h) from one YAML file; the defaults below are the defaults of
// the file's keys (config_schema.cpp declares the keys from them) and are documented with
// every key in docs/configuration.md. Units are SI and in the names ([s], [m], [deg]).
#ifndef AVM_FRAMEWORK_CONFIG_CONFIG_H_
#define AVM_FRAMEWORK_CONFIG_CONFIG_H_

#include <cstdint>
#include <string>
#include <vector>

#include "avm/sdk/params.h"
#include "framework/config/override.h"
#include "framework/config/problem.h"

namespace avm::config {

inline constexpr int kConfigVersion = 1;

// A stage implemented by a plugin: `{plugin: <name>, params: {...}}` in the file.
struct PluginSlot {
  std::string plugin;    // "" = the stage is off
  sdk::ParamSet params;  // typed by the plugin's declared parameters, defaults filled in
  Location location;     // where the slot is in the file, for later messages

  bool enabled() const { return !plugin.empty(); }
};

// Which rig the run uses and single keys changed in it (rig/rig_loader.h applies them).
struct RigSelection {
  std::string file;                 // resolved; "" = the source provides the rig
  std::vector<Override> overrides;  // rig key path → value, in the order given
};

struct InitOptions {
  // Data time after the first image within which every sensor the fusion mode requires must
  // have delivered, else the run fails naming the silent ones [s].
  double timeout_s = 5.0;
};

enum class RunMode { kOffline, kRealtime };

struct RuntimeOptions {
  RunMode mode = RunMode::kOffline;  // offline: as fast as possible, data time; realtime: paced
  bool strict = false;               // a dropped or out-of-order message fails the run
  double reorder_window_s = 0.1;     // how long messages wait to be put in time order [s]
  double realtime_rate = 1.0;        // realtime: playback speed (2.0 = twice real time)
};

// The keyframe filter (frontend/keyframe_filter.h): a keyframe when the fraction of the frame's
// class-aware cells new to the last keyframe exceeds min_difference, or after a fallback.
struct KeyframeOptions {
  double min_difference = 0.5;     // fraction of the frame's occupied cells new to the keyframe
  double cell_size_m = 0.1;        // class-aware occupancy cell [m]
  int min_points = 50;             // fewer points: the BEV footprints are compared instead
  double max_translation_m = 5.0;  // fallback: travel since the last keyframe [m]
  double max_rotation_deg = 30.0;  // fallback: turning since the last keyframe [deg]
  double max_interval_s = 5.0;     // fallback: data time [s]; 0 = no time trigger
};

// Tracking in odom (frontend/tracker.h).
struct TrackingOptions {
  int local_map_keyframes = 10;  // recent keyframes whose points the matcher registers against
  int min_match_points = 30;     // fewer points in a frame (after the voxel filter): no match
  double voxel_m = 0.1;          // per-class voxel filter of frame and local map [m]; 0 = off
  double match_gate = 300.0;     // squared Mahalanobis distance beyond which a match is
                                 // down-weighted (tracker.h); 0 = off
  double match_covariance_scale = 30.0;  // factor on the matcher's covariance (tracker.h)
};

struct ExtractionOptions {
  int pixel_stride = 2;    // semantic points from every n-th BEV pixel in u and v
  int max_points = 20000;  // per frame, thinned evenly beyond this
  // Pixels the flare remover marks as flare give no point: a removed flare leaves residue
  // that moves with the vehicle, which registration would follow.
  bool skip_flare_pixels = true;
};

struct FrontendOptions {
  PluginSlot stitcher;       // fisheye images → BEV (family stitcher)
  PluginSlot flare_remover;  // BEV de-flaring (family flare_remover)
  PluginSlot segmenter;      // BEV → class labels (family segmenter)
  PluginSlot matcher;        // frame-to-submap registration (family matcher)
  // A perception cache (perception.avmpc of a run with output.save_perception) whose frames
  // replace the stitcher, flare remover and segmenter; the source then streams no images.
  // "" = perceive the source's images.
  std::string perception_cache;
  KeyframeOptions keyframe;
  TrackingOptions tracking;
  ExtractionOptions extraction;
};

struct SubmapOptions {
  int keyframes_per_submap = 10;  // keyframes inserted into one submap
  // The next submap starts when the current one holds this fraction of its keyframes
  // (the paper's 50 % overlap).
  double next_submap_at = 0.5;
  double voxel_m = 0.05;  // [m] per-class voxel filter of a frozen submap's points; 0 = off
};

enum class PoseGraphMode { kSe2, kSe3 };
enum class LoopLoss { kNone, kHuber, kCauchy };

struct PoseGraphOptions {
  PoseGraphMode mode = PoseGraphMode::kSe2;  // se2: x, y, yaw (DESIGN §5); se3 for ramps
  int max_iterations = 50;                   // Ceres iterations per global optimization
  LoopLoss loop_loss = LoopLoss::kCauchy;    // robust loss of the loop edges
  double loop_loss_scale = 10.0;             // [-] in whitened residual units
};

struct BackendOptions {
  bool enabled = true;                // submaps and the global map from the tracked keyframes
  bool kinematic_constraints = true;  // keyframe–keyframe edges from the fusion mode ("Add.")
  PluginSlot loop_detector;           // family loop_detector (ordinary or spq)
  int loop_query_keyframes = 20;      // keyframes in a loop query (mapping/mapper.h)
  SubmapOptions submap;
  PoseGraphOptions pose_graph;
};

// docs/dds.md.
struct DdsOptions {
  bool enabled = false;                   // publish pose, odometry, tf, status, map
  int domain_id = -1;                     // -1: $ROS_DOMAIN_ID when set, else 0
  std::string topic_prefix = "avm_slam";  // rt/<prefix>/pose, ...; rt/tf always
  // Unicast discovery peers; [] = Cyclone's own configuration ($CYCLONEDDS_URI or multicast).
  std::vector<std::string> peers = {"127.0.0.1"};
  bool publish_odom_tf = false;  // odom → base_link on rt/tf besides map → odom
  double deadline_s = 0.3;       // pose and odometry deadline QoS [s]
  int queue_capacity = 64;       // frames waiting for the publishing thread (oldest dropped)
  int wait_for_subscribers = 0;  // before the run: pose subscribers to wait for
  double wait_timeout_s = 10.0;  // ... at most this long [s]
  double linger_s = 0.0;         // after the run: stay for late joiners this long [s]
};

struct OutputOptions {
  std::string run_dir = "runs/latest";  // relative to the working folder; resolved when loaded
  int save_label_images_every = 50;     // every n-th keyframe's label image; 0 = none
  // Record the back-end's input (mapping_input.avmkf, framework/mapping/keyframe_log.h) so
  // that `avm-slam map` can replay the back-end.
  bool save_mapping_input = false;
  // Record every perceived frame's semantic points (perception.avmpc,
  // framework/frontend/perception_cache.h) so that runs can replay them through
  // frontend.perception_cache with other fusion modes and matchers.
  bool save_perception = false;
  DdsOptions dds;
};

// A semantic class (DESIGN §5); id 255 is reserved for "ignore".
struct SemanticClass {
  int id = 0;
  std::string name;
  double spq_weight = 1.0;  // weight in the SPQ loop detector's scoring
};

// DESIGN §5: 0 background, 1 lane line, 2 parking-slot line, 3 zebra crossing, 4 arrow,
// 5 other paint.
std::vector<SemanticClass> default_classes();

struct Config {
  int config_version = kConfigVersion;
  int64_t seed = 1;                      // all randomness is keyed by it
  std::vector<std::string> plugin_dirs;  // resolved; searched before AVM_PLUGIN_PATH
  RigSelection rig;
  PluginSlot source;
  InitOptions init;
  RuntimeOptions runtime;
  PluginSlot fusion;
  FrontendOptions frontend;
  BackendOptions backend;
  OutputOptions output;
  std::vector<SemanticClass> classes = default_classes();
};

const char* run_mode_name(RunMode mode);
const char* pose_graph_mode_name(PoseGraphMode mode);
const char* loop_loss_name(LoopLoss loss);  // "none", "huber", "cauchy"

// Equal content; the locations of slots and overrides are not compared.
bool operator==(const PluginSlot& a, const PluginSlot& b);
bool operator==(const RigSelection& a, const RigSelection& b);
bool operator==(const InitOptions& a, const InitOptions& b);
bool operator==(const RuntimeOptions& a, const RuntimeOptions& b);
bool operator==(const KeyframeOptions& a, const KeyframeOptions& b);
bool operator==(const ExtractionOptions& a, const ExtractionOptions& b);
bool operator==(const FrontendOptions& a, const FrontendOptions& b);
bool operator==(const SubmapOptions& a, const SubmapOptions& b);
bool operator==(const PoseGraphOptions& a, const PoseGraphOptions& b);
bool operator==(const BackendOptions& a, const BackendOptions& b);
bool operator==(const DdsOptions& a, const DdsOptions& b);
bool operator==(const OutputOptions& a, const OutputOptions& b);
bool operator==(const SemanticClass& a, const SemanticClass& b);
bool operator==(const Config& a, const Config& b);

}  // namespace avm::config

#endif  // AVM_FRAMEWORK_CONFIG_CONFIG_H_
