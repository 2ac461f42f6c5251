// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// PluginInstance: one live instance of a plugin, owned by the kernel. It keeps its library
// loaded, its parameters and its host-services table alive for as long as it lives, and
// destroys the instance through the plugin's table.
#ifndef AVM_FRAMEWORK_PLUGIN_PLUGIN_INSTANCE_H_
#define AVM_FRAMEWORK_PLUGIN_PLUGIN_INSTANCE_H_

#include <memory>
#include <string>

#include "avm/sdk/abi.h"
#include "avm/sdk/params.h"
#include "framework/plugin/plugin_library.h"

namespace avm::plugin {

class InstanceHost;

class PluginInstance {
 public:
  PluginInstance(PluginLibrary library, std::unique_ptr<sdk::ParamSet> params,
                 std::unique_ptr<InstanceHost> host, avm_instance* instance);
  PluginInstance(PluginInstance&&) noexcept;
  PluginInstance& operator=(PluginInstance&&) noexcept;
  ~PluginInstance();

  const PluginLibrary& library() const { return library_; }
  avm_instance* handle() const { return instance_; }
  // The family table, e.g. table<avm_camera_model_table>(); check library().info().family.
  template <typename Table>
  const Table* table() const {
    return static_cast<const Table*>(library_.descriptor().family_table);
  }
  // A family client (sdk::CameraModel, sdk::Segmenter, ...) calling this instance.
  template <typename Client, typename Table>
  Client client() const {
    return Client(instance_, table<Table>());
  }

 private:
  PluginLibrary library_;
  std::unique_ptr<sdk::ParamSet> params_;  // the plugin holds views into it
  std::unique_ptr<InstanceHost> host_;
  avm_instance* instance_ = nullptr;
};

}  // namespace avm::plugin

#endif  // AVM_FRAMEWORK_PLUGIN_PLUGIN_INSTANCE_H_
