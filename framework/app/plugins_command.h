// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// `avm-slam plugins`: every discovered plugin (family, name, version, library, fingerprint),
// refused and shadowed libraries with their reasons; --describe NAME for a parameter table;
// --check to create each plugin once with default parameters (in a child process); --json.
#ifndef AVM_FRAMEWORK_APP_PLUGINS_COMMAND_H_
#define AVM_FRAMEWORK_APP_PLUGINS_COMMAND_H_

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace avm::app {

struct PluginsOptions {
  std::vector<std::string> plugin_dirs;
  std::string describe;
  bool json = false;
  bool check = false;
  bool no_probe = false;
};

// Registers the subcommand on `app`; the callback stores its exit code in *exit_code.
void add_plugins_command(CLI::App& app, int* exit_code);

int run_plugins_command(const PluginsOptions& options);

}  // namespace avm::app

#endif  // AVM_FRAMEWORK_APP_PLUGINS_COMMAND_H_
