// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// What the configuration needs to know about plugins: which names exist per family and the
// parameters each declares. An interface, so that configuration does not depend on how
// plugins are discovered (registry_plugin_schemas.h adapts plugin::PluginRegistry; tests use
// a fixed table).
//
// Thread-safety: implementations are read-only after construction.
#ifndef AVM_FRAMEWORK_CONFIG_PLUGIN_SCHEMAS_H_
#define AVM_FRAMEWORK_CONFIG_PLUGIN_SCHEMAS_H_

#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "avm/sdk/params.h"

namespace avm::config {

class PluginSchemas {
 public:
  virtual ~PluginSchemas() = default;
  // The declared parameters of that plugin, or null when no such plugin is known. The list
  // stays valid while this object lives.
  virtual const std::vector<sdk::ParamSpec>* find(avm_family family,
                                                  const std::string& name) const = 0;
  // The names known for a family, sorted.
  virtual std::vector<std::string> names(avm_family family) const = 0;
};

}  // namespace avm::config

#endif  // AVM_FRAMEWORK_CONFIG_PLUGIN_SCHEMAS_H_
