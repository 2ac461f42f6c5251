// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "run_command.h"

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "avm/sdk/family.h"
#include "exit_codes.h"
#include "framework/plugin/plugin_registry.h"

namespace avm::app {
namespace {

struct RunOptions {
  std::vector<std::string> plugin_dirs;
};

// The pipeline in order (DESIGN.md §1); each stage lands with its issue.
const char* const kStagesNotBuilt =
    "configuration and rig, runtime and run directory, camera models, garage simulator, "
    "stitching, flare removal, segmentation, fusion modes, semantic ICP, submaps, loop "
    "closure, pose graph, DDS output, evaluation";

int run(const RunOptions& options) {
  plugin::DiscoveryOptions discovery;
  discovery.plugin_dirs = options.plugin_dirs;
  const plugin::PluginRegistry registry = plugin::PluginRegistry::discover(discovery);
  std::cout << "plugin kernel: " << registry.plugins().size() << " plugin(s) discovered";
  for (const auto& family : sdk::kFamilies) {
    size_t count = 0;
    for (const auto& p : registry.plugins()) {
      count += p.info().family == family.family ? 1 : 0;
    }
    if (count > 0) {
      std::cout << ", " << count << " " << family.name;
    }
  }
  std::cout << "; " << registry.refused().size() << " refused";
  std::cout << "\n";
  for (const auto& r : registry.refused()) {
    std::cout << "  refused: " << r.message() << "\n";
  }
  std::cout << "avm-slam run: stages not built yet: " << kStagesNotBuilt << "\n";
  return kSuccess;
}

}  // namespace

void add_run_command(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run the SLAM pipeline on the configured source (default: the built-in simulated "
      "garage). Until every stage exists it runs the furthest one and names the rest.");
  cmd->add_option("--plugin-dir", options->plugin_dirs,
                  "Search this folder for plugins first (repeatable)");
  cmd->footer("Exit codes: 0 success, 1 runtime failure, 2 usage or configuration error.");
  cmd->callback([options, exit_code] { *exit_code = run(*options); });
}

}  // namespace avm::app
