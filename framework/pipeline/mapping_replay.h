// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Replays the mapping back-end on a recorded run (`avm-slam map`, docs/mapping.md "Replaying
// the back-end"): the keyframes of the input run's mapping_input.avmkf (keyframe_log.h, written
// with output.save_mapping_input) go through a MappingStage built from these options — submap
// size and overlap, kinematic constraints on or off, the pose-graph options, the loop detector
// and its thresholds — exactly as the run fed them, so the outputs equal a run's with the same
// back-end settings (the front-end and tracking are those of the recording).
//
// Reads from `input`: mapping_input.avmkf, trajectory.tum (the tracked poses, corrected into
// trajectory_map.tum), rig.yaml (for the plugins, when present), truth/ (for the accuracy).
// Writes into `run` what the run's back-end writes (mapping_stage.h), copies of
// trajectory.tum, rig.yaml and every file under truth/, and summary.json with "mapping" and
// "replay_of".
#ifndef AVM_FRAMEWORK_PIPELINE_MAPPING_REPLAY_H_
#define AVM_FRAMEWORK_PIPELINE_MAPPING_REPLAY_H_

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "framework/config/config.h"
#include "framework/io/run_directory.h"
#include "framework/plugin/plugin_registry.h"

namespace avm::pipeline {

struct ReplayOptions {
  config::BackendOptions backend;
  config::PluginSlot matcher;  // the loop detector's matcher (frontend.matcher)
  std::vector<config::SemanticClass> classes = config::default_classes();
  int threads = 1;  // thread budget of each plugin instance
};

struct ReplayReport {
  int64_t keyframes = 0;
  nlohmann::json mapping;  // summary.json's "mapping"
  nlohmann::json timing;   // timing.json's "mapping"
};

// Throws std::runtime_error naming the file for a missing or malformed input, sdk::Error for
// plugin failures and invalid options.
ReplayReport replay_mapping(const plugin::PluginRegistry& registry, const ReplayOptions& options,
                            const std::filesystem::path& input, const io::RunDirectory& run);

}  // namespace avm::pipeline

#endif  // AVM_FRAMEWORK_PIPELINE_MAPPING_REPLAY_H_
