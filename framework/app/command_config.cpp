// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/app/command_config.h"

#include "framework/config/registry_plugin_schemas.h"

namespace avm::app {

CommandConfig load_command_config(const std::string& config, const std::vector<std::string>& sets,
                                  const std::vector<std::string>& plugin_dirs) {
  plugin::DiscoveryOptions discovery;
  discovery.plugin_dirs = plugin_dirs;
  for (const auto& d : config::plugin_dirs_of(config, sets)) {
    discovery.plugin_dirs.push_back(d);
  }
  CommandConfig out;
  out.registry =
      std::make_unique<plugin::PluginRegistry>(plugin::PluginRegistry::discover(discovery));
  const config::RegistryPluginSchemas schemas(*out.registry);
  out.loaded = config::load_config(config, sets, &schemas);
  return out;
}

}  // namespace avm::app
