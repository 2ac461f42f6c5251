// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// What the subcommands that run a configuration share: discover the plugins (--plugin-dir
// first, then the configuration's plugin_dirs, then the usual order) and load the
// configuration, with --set overrides, checked against their schemas.
#ifndef AVM_FRAMEWORK_APP_COMMAND_CONFIG_H_
#define AVM_FRAMEWORK_APP_COMMAND_CONFIG_H_

#include <memory>
#include <string>
#include <vector>

#include "framework/config/config_loader.h"
#include "framework/plugin/plugin_registry.h"

namespace avm::app {

struct CommandConfig {
  std::unique_ptr<plugin::PluginRegistry> registry;
  config::LoadedConfig loaded;
};

// Throws config::ConfigError with every problem of the file and the overrides.
CommandConfig load_command_config(const std::string& config, const std::vector<std::string>& sets,
                                  const std::vector<std::string>& plugin_dirs);

}  // namespace avm::app

#endif  // AVM_FRAMEWORK_APP_COMMAND_CONFIG_H_
