// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// `avm-slam optimize FILE.g2o`: reads a g2o pose graph, initializes it (vertices, odometry chain
// or chordal), solves it with the pose-graph core (framework/backend) and prints the figures:
// iterations, χ² before and after, SE-Sync's F, time and the termination reason; --out writes
// the optimized graph as g2o, --json prints one JSON object instead.
#ifndef AVM_FRAMEWORK_APP_OPTIMIZE_COMMAND_H_
#define AVM_FRAMEWORK_APP_OPTIMIZE_COMMAND_H_

#include <CLI/CLI.hpp>
#include <string>

namespace avm::app {

struct OptimizeOptions {
  std::string input;
  std::string init;  // "" = vertices when the file has them, else chordal
  std::string objective = "chi2";
  std::string out;
  int threads = 1;
  int max_iterations = 500;
  double tolerance = 1e-12;
  bool json = false;
  bool verbose = false;
};

// Registers the subcommand on `app`; the callback stores its exit code in *exit_code.
void add_optimize_command(CLI::App& app, int* exit_code);

int run_optimize_command(const OptimizeOptions& options);

}  // namespace avm::app

#endif  // AVM_FRAMEWORK_APP_OPTIMIZE_COMMAND_H_
