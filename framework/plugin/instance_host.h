// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// InstanceHost: the host-services table (abi.h avm_host_services) given to one instance:
// log lines attributed to the instance, the kernel's clock, and create_instance, through which
// the instance composes other plugins found by the registry.
#ifndef AVM_FRAMEWORK_PLUGIN_INSTANCE_HOST_H_
#define AVM_FRAMEWORK_PLUGIN_INSTANCE_HOST_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "avm/sdk/rig.h"

namespace avm::plugin {

class PluginRegistry;

// Data time offline, steady time in real time [ns].
using Clock = std::function<int64_t()>;

class InstanceHost {
 public:
  // `chain`: the plugin names from the kernel's instance down to this one, which is last.
  // `rig` (may be null) is handed on to the instances this one composes.
  InstanceHost(const PluginRegistry* registry, std::string instance_name, Clock clock,
               std::vector<std::string> chain, std::shared_ptr<const sdk::Rig> rig = nullptr);
  InstanceHost(const InstanceHost&) = delete;
  InstanceHost& operator=(const InstanceHost&) = delete;

  // Valid for this object's life.
  const avm_host_services* services() const { return &services_; }
  const std::string& instance_name() const { return instance_name_; }

 private:
  static void log(void* context, avm_log_level level, const char* message);
  static int64_t now_ns(void* context);
  static avm_status create_instance(void* context, avm_family family, const char* name,
                                    const avm_param_set* params, avm_instance_ref* out,
                                    avm_error* error);
  static void destroy_instance(void* context, avm_instance_ref* ref);

  const PluginRegistry* registry_;
  std::string instance_name_;
  Clock clock_;
  std::vector<std::string> chain_;  // refuses a plugin that (indirectly) creates itself
  std::shared_ptr<const sdk::Rig> rig_;
  avm_host_services services_{};
};

}  // namespace avm::plugin

#endif  // AVM_FRAMEWORK_PLUGIN_INSTANCE_HOST_H_
