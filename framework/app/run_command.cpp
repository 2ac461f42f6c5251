// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/app/run_command.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "avm/sdk/family.h"
#include "framework/app/exit_codes.h"
#include "framework/app/run_report.h"
#include "framework/app/run_stages.h"
#include "framework/config/config_loader.h"
#include "framework/config/problem.h"
#include "framework/config/registry_plugin_schemas.h"
#include "framework/eval/run_accuracy.h"
#include "framework/eval/run_perception.h"
#include "framework/io/run_directory.h"
#include "framework/pipeline/pipeline.h"
#include "framework/plugin/plugin_registry.h"
#include "framework/rig/rig_loader.h"
#include "framework/runtime/initialization_gate.h"
#include "framework/runtime/sensor_event.h"

namespace avm::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct RunOptions {
  std::string config;  // "" = the built-in configs/default.yaml
  std::vector<std::string> sets;
  std::vector<std::string> plugin_dirs;
  std::string run_dir;  // "" = output.run_dir
  // The thread budget of each plugin instance: this machine's cores, at most 8. Offline output
  // does not depend on it.
  int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 8);
  bool strict = false;
  bool print_config = false;
  bool progress = true;
  std::vector<std::string> command_line;
};

std::string file_name(const std::string& path) { return fs::path(path).filename().string(); }

json plugin_json(const plugin::PluginRegistry& registry, avm_family family,
                 const std::string& name) {
  const plugin::PluginLibrary* library = registry.find(family, name);
  return {{"name", name}, {"version", library != nullptr ? library->info().version : ""}};
}

int run(const RunOptions& options) {
  std::vector<std::string> sets = options.sets;
  if (options.strict) sets.push_back("runtime.strict=true");

  plugin::DiscoveryOptions discovery;
  discovery.plugin_dirs = options.plugin_dirs;
  config::LoadedConfig loaded;
  rig::LoadedRig rig;
  std::unique_ptr<plugin::PluginRegistry> registry;
  try {
    for (const auto& d : config::plugin_dirs_of(options.config, sets)) {
      discovery.plugin_dirs.push_back(d);
    }
    registry =
        std::make_unique<plugin::PluginRegistry>(plugin::PluginRegistry::discover(discovery));
    const config::RegistryPluginSchemas schemas(*registry);
    loaded = config::load_config(options.config, sets, &schemas);
    if (options.print_config) {
      std::cout << config::print_config(loaded);
      return kSuccess;
    }
    if (!loaded.config.rig.file.empty()) {
      rig = rig::load_rig(loaded.config.rig.file, loaded.config.rig.overrides, &schemas);
      for (const auto& w : rig.warnings) std::cerr << "warning: " << w.to_string() << "\n";
    }
  } catch (const config::ConfigError& e) {
    std::cerr << e.what() << (std::string(e.what()).back() == '\n' ? "" : "\n");
    return kUsage;
  }
  for (const auto& r : registry->refused()) std::cerr << "warning: refused " << r.message() << "\n";

  const config::Config& c = loaded.config;
  std::cout << "configuration: " << loaded.file << " (valid)";
  if (!c.rig.file.empty()) {
    std::cout << "; rig: " << rig.file << " (" << rig.rig.cameras.size() << " cameras, BEV "
              << rig.rig.bev.width_px << "x" << rig.rig.bev.height_px << ")";
  } else if (c.source.enabled()) {
    std::cout << "; rig: the source's";
  }
  std::cout << "\n";
  const std::vector<std::string> not_run = stages_not_run(c);
  if (!c.source.enabled()) {
    std::cout << stages_line(not_run) << "\n";
    return kSuccess;
  }

  const fs::path run_dir =
      options.run_dir.empty() ? fs::path(c.output.run_dir) : fs::path(options.run_dir);
  const io::RunDirectory run = io::RunDirectory::create(run_dir);
  run.write_json(
      io::kRunManifestFile,
      {{"avm_slam", AVM_VERSION},
       {"git", AVM_GIT_SHA},
       {"plugin_abi", std::to_string(AVM_ABI_MAJOR) + "." + std::to_string(AVM_ABI_MINOR)},
       {"seed", c.seed},
       {"config", file_name(loaded.file)},
       {"rig", c.rig.file.empty() ? "" : file_name(rig.file)},
       {"source", plugin_json(*registry, AVM_FAMILY_SOURCE, c.source.plugin)},
       {"fusion", plugin_json(*registry, AVM_FAMILY_FUSION_MODE, c.fusion.plugin)}});
  run.write_text("config.yaml", config::print_config(loaded));
  if (!c.rig.file.empty()) run.write_text("rig.yaml", rig::print_rig(rig));

  pipeline::PipelineOptions pipeline_options;
  pipeline_options.source = c.source;
  pipeline_options.fusion = c.fusion;
  pipeline_options.rig_from_source = c.rig.file.empty();
  pipeline_options.rig_overrides = c.rig.overrides;
  if (!c.rig.file.empty()) pipeline_options.rig = rig.rig;
  pipeline_options.frontend = c.frontend;
  pipeline_options.backend = c.backend;
  pipeline_options.classes = c.classes;
  pipeline_options.class_count = 1;
  for (const config::SemanticClass& k : c.classes) {
    pipeline_options.class_count = std::max(pipeline_options.class_count, k.id + 1);
  }
  pipeline_options.save_label_images_every = c.output.save_label_images_every;
  pipeline_options.save_mapping_input = c.output.save_mapping_input;
  pipeline_options.save_perception = c.output.save_perception;
  if (c.output.dds.enabled) {
    pipeline_options.dds = pipeline::dds_run_options(c.output.dds);
  }
  pipeline_options.init.timeout_s = c.init.timeout_s;
  pipeline_options.reorder.reorder_window_ns =
      static_cast<int64_t>(std::llround(c.runtime.reorder_window_s * 1e9));
  pipeline_options.reorder.strict_stamps = c.runtime.strict;
  pipeline_options.real_time = c.runtime.mode == config::RunMode::kRealtime;
  pipeline_options.real_time_rate = c.runtime.realtime_rate;
  pipeline_options.threads = options.threads;
  pipeline_options.stages_not_run = not_run;
  // On stdout, between the run's start and its summary; redrawn in place on a terminal.
  pipeline::RunProgress progress(&std::cout, isatty(fileno(stdout)) == 1);
  if (options.progress) pipeline_options.progress = &progress;

  pipeline::RunReport report;
  try {
    report = pipeline::run_pipeline(*registry, pipeline_options, run);
  } catch (const std::exception& e) {
    std::cerr << "avm-slam run: " << e.what() << "\n"
              << "run directory: " << run.path().string()
              << " (summary.json records the failure)\n";
    return kRuntimeFailure;
  }
  report.timing["command_line"] = options.command_line;
  report.timing["run_dir"] = fs::absolute(run.path()).string();
  run.write_json("timing.json", report.timing);

  std::cout << "run directory: " << run.path().string() << "\n";
  if (!report.rig.empty()) {
    std::cout << "rig: " << report.rig << "\n";
  }
  std::cout << "frames: " << report.images << " images, " << report.poses << " poses";
  if (report.initialized_at_ns) {
    std::cout << " (initialized at t=" << runtime::format_stamp(*report.initialized_at_ns) << " s)";
  }
  std::cout << "; sensors: " << report.counts_summary << "\n";
  if (report.perception_frames > 0 && report.perception_input == "cache") {
    std::cout << "perception: " << report.perception_frames << " frames replayed from "
              << c.frontend.perception_cache << ", " << std::llround(report.mean_points)
              << " semantic points per frame\n";
  } else if (report.perception_frames > 0) {
    std::cout << "perception: " << report.perception_frames << " frames from "
              << (report.perception_input == "cameras" ? "the stitched cameras" : "BEV frames")
              << ", " << std::llround(report.mean_points) << " semantic points per frame; "
              << report.label_images << " label images in " << (run.path() / "labels").string()
              << "\n";
    std::cout << "accuracy: " << eval::to_string(eval::evaluate_run_perception(run.path())) << "\n";
  }
  if (!report.tracking.is_null()) {
    const nlohmann::json& t = report.tracking;
    std::cout << "tracking: " << t["frames"].get<int64_t>() << " frames, "
              << t["matched"].get<int64_t>() << " matched by "
              << (t["matcher"].get<std::string>().empty() ? std::string("no matcher")
                                                          : t["matcher"].get<std::string>())
              << " (" << t["degenerate"].get<int64_t>() << " degenerate, "
              << t["gated"].get<int64_t>() << " down-weighted by the gate), "
              << t["keyframes"].get<int64_t>() << " keyframes; mean match score "
              << std::round(t["mean_score"].get<double>() * 1000.0) / 1000.0 << "\n";
  }
  if (!report.mapping.is_null()) {
    std::cout << mapping_line(report.mapping, run.path()) << "\n";
  }
  if (c.fusion.enabled()) {
    std::cout << "accuracy: " << eval::to_string(eval::evaluate_run_accuracy(run.path())) << "\n";
    if (!report.mapping.is_null()) {
      print_map_accuracy(run.path(), c.backend.loop_detector.enabled(), std::cout);
    }
  } else {
    std::cout << "accuracy: trajectory none yet (no fusion mode configured, so no trajectory to "
                 "compare; ground truth is in "
              << (run.path() / "truth").string() << ")\n";
  }
  std::cout << stages_line(not_run) << "\n";
  return kSuccess;
}

}  // namespace

void add_run_command(CLI::App& app, const std::vector<std::string>& command_line, int* exit_code) {
  auto options = std::make_shared<RunOptions>();
  options->command_line = command_line;
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run the SLAM pipeline on the configured source (default: the built-in simulated garage, "
      "configs/default.yaml) and write a run directory. Until every stage exists it runs the "
      "furthest one and names the rest.");
  cmd->add_option("-c,--config", options->config,
                  "Configuration file (default: the built-in configs/default.yaml)");
  cmd->add_option("--set", options->sets,
                  "Override one key, e.g. --set init.timeout_s=2 or "
                  "--set fusion.params.mode=wheel (repeatable; applied in order)");
  cmd->add_flag("--print-config", options->print_config,
                "Print the effective configuration with every default, then exit; feeding it "
                "back with --config reproduces the run");
  cmd->add_option("--plugin-dir", options->plugin_dirs,
                  "Search this folder for plugins first (repeatable)");
  cmd->add_option("--run-dir", options->run_dir,
                  "Write the run here instead of output.run_dir (a previous run there is "
                  "replaced; any other non-empty folder is refused)");
  cmd->add_option("--threads", options->threads,
                  "Thread budget of each plugin instance (default: this machine's cores, at most "
                  "8); offline output does not depend on it")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("!--no-progress", options->progress,
                "Print no progress line (frames, frames per second, time left) while running; "
                "by default it is redrawn on a terminal and written every 10 s otherwise");
  cmd->add_flag("--strict", options->strict,
                "Fail on a sample out of time order instead of dropping it "
                "(same as --set runtime.strict=true)");
  cmd->footer(
      "Outputs: see docs/run-output.md. Configuration keys: docs/configuration.md.\n"
      "Exit codes: 0 success, 1 runtime failure (e.g. a required sensor never gave data), "
      "2 usage or configuration error (every problem is listed as file:line:col: key: "
      "expectation).");
  cmd->callback([options, exit_code] { *exit_code = run(*options); });
}

}  // namespace avm::app
