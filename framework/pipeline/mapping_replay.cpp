// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/pipeline/mapping_replay.h"

#include <memory>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <string>

#include "avm/sdk/sdk.h"
#include "framework/config/registry_plugin_schemas.h"
#include "framework/io/tum_trajectory.h"
#include "framework/mapping/keyframe_log.h"
#include "framework/pipeline/loop_closure.h"
#include "framework/pipeline/mapping_stage.h"
#include "framework/rig/rig_loader.h"
#include "framework/rig/sdk_rig.h"

namespace avm::pipeline {
namespace {

namespace fs = std::filesystem;

// Copies `relative` from the input run into the replay's run directory.
void copy_into(const fs::path& input, const io::RunDirectory& run, const fs::path& relative) {
  const fs::path target = run.path() / relative;
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  fs::copy_file(input / relative, target, fs::copy_options::overwrite_existing, ec);
  if (ec) throw std::runtime_error(target.string() + ": cannot copy: " + ec.message());
}

fs::path required(const fs::path& input, const char* relative, const char* hint) {
  const fs::path path = input / relative;
  if (!fs::is_regular_file(path)) {
    throw std::runtime_error(path.string() + ": missing; " + hint);
  }
  return path;
}

}  // namespace

ReplayReport replay_mapping(const plugin::PluginRegistry& registry, const ReplayOptions& options,
                            const fs::path& input, const io::RunDirectory& run) {
  if (!options.backend.enabled) {
    throw sdk::invalid_argument("backend.enabled: false leaves nothing to replay");
  }
  const fs::path log_path =
      required(input, mapping::kKeyframeLogFile,
               "record one with `avm-slam run --set output.save_mapping_input=true`");
  const fs::path tracked_path =
      required(input, "trajectory.tum", "the input is not a tracked run's directory");
  const std::vector<mapping::MappingKeyframe> keyframes = mapping::read_keyframe_log(log_path);
  const std::vector<io::StampedPose> tracked = io::read_tum_trajectory(tracked_path);

  std::shared_ptr<const sdk::Rig> rig;
  if (fs::is_regular_file(input / "rig.yaml")) {
    const config::RegistryPluginSchemas schemas(registry);
    const fs::path rig_path = input / "rig.yaml";
    rig = std::make_shared<const sdk::Rig>(
        rig::to_sdk_rig(rig::load_rig(rig_path.string(), {}, &schemas).rig));
  }
  const auto instance = [&](const std::string& slot) {
    plugin::InstanceOptions o;
    o.instance_name = slot;
    o.thread_budget = options.threads;
    o.rig = rig;
    return o;
  };
  std::optional<LoopClosure> loops;
  if (options.backend.loop_detector.enabled()) {
    loops.emplace(registry, options.matcher, options.backend.loop_detector, options.classes,
                  instance("backend.loop_detector.matcher"), instance("backend.loop_detector"));
  }
  MappingStage stage(options.backend, options.classes, nullptr,
                     loops ? loops->detector() : nullptr);
  for (const mapping::MappingKeyframe& k : keyframes) {
    stage.add(k);
  }
  stage.finish(tracked, run);

  // What the evaluations of the replay read beside its own outputs: the tracked poses, the
  // rig (the BEV footprint) and the ground truth.
  copy_into(input, run, "trajectory.tum");
  if (fs::is_regular_file(input / "rig.yaml")) copy_into(input, run, "rig.yaml");
  if (fs::is_directory(input / "truth")) {
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(input / "truth")) {
      if (e.is_regular_file()) copy_into(input, run, fs::relative(e.path(), input));
    }
  }
  ReplayReport report;
  report.keyframes = static_cast<int64_t>(keyframes.size());
  report.mapping = stage.summary();
  report.timing = stage.timing();
  run.write_json("summary.json", {{"status", "ok"},
                                  {"replay_of", fs::absolute(input).lexically_normal().string()},
                                  {"mapping", report.mapping}});
  return report;
}

}  // namespace avm::pipeline
