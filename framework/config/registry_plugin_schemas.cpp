// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/registry_plugin_schemas.h"

#include <algorithm>

namespace avm::config {

const std::vector<sdk::ParamSpec>* RegistryPluginSchemas::find(avm_family family,
                                                               const std::string& name) const {
  const plugin::PluginLibrary* library = registry_.find(family, name);
  return library != nullptr ? &library->info().params : nullptr;
}

std::vector<std::string> RegistryPluginSchemas::names(avm_family family) const {
  std::vector<std::string> out;
  for (const auto& library : registry_.plugins()) {
    if (library.info().family == family) {
      out.push_back(library.info().name);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace avm::config
