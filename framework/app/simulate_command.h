// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// `avm-slam simulate`: streams the configured source (the garage simulator by default, any
// source plugin) into a dataset folder (docs/dataset.md) that the `dataset` source plugin
// reads back: estimates the size first and refuses when it exceeds the free disk space, writes
// every event as it comes (images as PNG, motion as CSV, ground truth as TUM), the source's rig
// and static truth files, a preview strip, and dataset.yaml last. Same seed and configuration
// give byte-identical files for any --threads.
#ifndef AVM_FRAMEWORK_APP_SIMULATE_COMMAND_H_
#define AVM_FRAMEWORK_APP_SIMULATE_COMMAND_H_

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace avm::app {

struct SimulateOptions {
  std::string config;  // "" = the built-in configs/default.yaml
  std::vector<std::string> sets;
  std::vector<std::string> plugin_dirs;
  std::string out;             // the dataset folder
  std::string name;            // dataset.yaml's name; "" = the folder's name
  int64_t max_frames = 0;      // image frames to write; 0 = all
  int threads = 1;             // the source's thread budget
  int64_t preview_frame = -1;  // the preview's frame index; -1 = the middle of the drive
  bool force = false;          // replace a previous dataset in `out`
};

// Registers the subcommand on `app`; the callback stores its exit code in *exit_code.
void add_simulate_command(CLI::App& app, int* exit_code);

int run_simulate_command(const SimulateOptions& options);

}  // namespace avm::app

#endif  // AVM_FRAMEWORK_APP_SIMULATE_COMMAND_H_
