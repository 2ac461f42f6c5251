// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The plugin registry of the build tree's in-tree plugins only (AVM_PLUGIN_OUTPUT_DIR, which the
// test's CMake target defines): no environment, no executable folder, no install prefix. Built
// once per test program; read from any thread.
#ifndef AVM_TESTS_SUPPORT_BUILD_TREE_REGISTRY_H_
#define AVM_TESTS_SUPPORT_BUILD_TREE_REGISTRY_H_

#include "framework/plugin/plugin_registry.h"

namespace avm::testing {

inline const plugin::PluginRegistry& build_tree_registry() {
  static const plugin::PluginRegistry instance = [] {
    plugin::DiscoveryOptions o;
    o.plugin_dirs = {AVM_PLUGIN_OUTPUT_DIR};
    o.use_environment = o.use_executable_dir = o.use_install_prefix = false;
    return plugin::PluginRegistry::discover(o);
  }();
  return instance;
}

}  // namespace avm::testing

#endif  // AVM_TESTS_SUPPORT_BUILD_TREE_REGISTRY_H_
