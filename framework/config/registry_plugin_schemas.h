// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// PluginSchemas over the plugins a plugin::PluginRegistry discovered (their descriptors'
// parameter declarations). The registry must outlive this object.
#ifndef AVM_FRAMEWORK_CONFIG_REGISTRY_PLUGIN_SCHEMAS_H_
#define AVM_FRAMEWORK_CONFIG_REGISTRY_PLUGIN_SCHEMAS_H_

#include <string>
#include <vector>

#include "framework/config/plugin_schemas.h"
#include "framework/plugin/plugin_registry.h"

namespace avm::config {

class RegistryPluginSchemas final : public PluginSchemas {
 public:
  explicit RegistryPluginSchemas(const plugin::PluginRegistry& registry) : registry_(registry) {}

  const std::vector<sdk::ParamSpec>* find(avm_family family,
                                          const std::string& name) const override;
  std::vector<std::string> names(avm_family family) const override;

 private:
  const plugin::PluginRegistry& registry_;
};

}  // namespace avm::config

#endif  // AVM_FRAMEWORK_CONFIG_REGISTRY_PLUGIN_SCHEMAS_H_
