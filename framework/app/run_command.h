// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// `avm-slam run`: the main job. It runs the configured pipeline and says in one line which
// stages the configuration leaves out (run_stages.h).
#ifndef AVM_FRAMEWORK_APP_RUN_COMMAND_H_
#define AVM_FRAMEWORK_APP_RUN_COMMAND_H_

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace avm::app {

// `command_line` is recorded in the run's timing.json.
void add_run_command(CLI::App& app, const std::vector<std::string>& command_line, int* exit_code);

}  // namespace avm::app

#endif  // AVM_FRAMEWORK_APP_RUN_COMMAND_H_
