// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/plugin/plugin_instance.h"

#include <utility>

#include "framework/plugin/instance_host.h"

namespace avm::plugin {

PluginInstance::PluginInstance(PluginLibrary library, std::unique_ptr<sdk::ParamSet> params,
                               std::unique_ptr<InstanceHost> host, avm_instance* instance)
    : library_(std::move(library)),
      params_(std::move(params)),
      host_(std::move(host)),
      instance_(instance) {}

PluginInstance::PluginInstance(PluginInstance&& other) noexcept
    : library_(other.library_),
      params_(std::move(other.params_)),
      host_(std::move(other.host_)),
      instance_(std::exchange(other.instance_, nullptr)) {}

PluginInstance& PluginInstance::operator=(PluginInstance&& other) noexcept {
  if (this != &other) {
    if (instance_ != nullptr) {
      library_.table().destroy(instance_);
    }
    library_ = other.library_;
    params_ = std::move(other.params_);
    host_ = std::move(other.host_);
    instance_ = std::exchange(other.instance_, nullptr);
  }
  return *this;
}

PluginInstance::~PluginInstance() {
  if (instance_ != nullptr) {
    library_.table().destroy(instance_);
  }
}

}  // namespace avm::plugin
