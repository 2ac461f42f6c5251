// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Loading, checking and printing the run configuration (DESIGN.md §4).
//
//   plugin::PluginRegistry registry = plugin::PluginRegistry::discover(...);
//   RegistryPluginSchemas schemas(registry);
//   LoadedConfig loaded = load_config("configs/x.yaml", {"runtime.strict=true"}, &schemas);
//   std::cout << print_config(loaded);
//
// The whole file and every override are checked before anything runs; all problems come at
// once in a ConfigError, one `file:line:col: key.path: message` line each. Relative paths
// resolve against the file's folder (output.run_dir against the working folder) and are
// stored absolute, so the printed configuration reproduces the run from any folder.
#ifndef AVM_FRAMEWORK_CONFIG_CONFIG_LOADER_H_
#define AVM_FRAMEWORK_CONFIG_CONFIG_LOADER_H_

#include <string>
#include <vector>

#include "framework/config/config.h"
#include "framework/config/document.h"
#include "framework/config/plugin_schemas.h"

namespace avm::config {

struct LoadedConfig {
  Config config;
  std::string file;      // as messages name it ("<built-in>/configs/default.yaml" for "")
  std::string base_dir;  // relative paths in it were resolved against this folder
  DocNode effective;     // the checked document with every default: what print_config writes
};

// `path` "" loads the built-in configs/default.yaml. `overrides` are "key.path=value" texts
// (the --set arguments), applied in order before validation. `schemas` null: plugin names are
// not checked and plugin parameter types are inferred from the YAML (for tools that do not
// discover plugins). Throws ConfigError with every problem.
LoadedConfig load_config(const std::string& path, const std::vector<std::string>& overrides,
                         const PluginSchemas* schemas);

// As load_config, from text; `file` names it in messages and its folder is the base of
// relative paths.
LoadedConfig load_config_text(const std::string& text, const std::string& file,
                              const std::vector<std::string>& overrides,
                              const PluginSchemas* schemas);

// The effective configuration as YAML, every default filled in (--print-config). Loading it
// gives an equal Config and printing that again gives the same bytes.
std::string print_config(const LoadedConfig& loaded);

// The plugin folders the file (with overrides) names, resolved, for discovering plugins before
// the full check (which needs the plugins' schemas). Lenient: a malformed plugin_dirs or a bad
// override is left for load_config to report. Throws ConfigError only when the file cannot be
// read or parsed.
std::vector<std::string> plugin_dirs_of(const std::string& path,
                                        const std::vector<std::string>& overrides);

}  // namespace avm::config

#endif  // AVM_FRAMEWORK_CONFIG_CONFIG_LOADER_H_
