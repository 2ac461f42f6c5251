// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/plugin/instance_host.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <utility>

#include "avm/sdk/status.h"
#include "framework/plugin/plugin_registry.h"

namespace avm::plugin {
namespace {

int64_t steady_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

InstanceHost::InstanceHost(const PluginRegistry* registry, std::string instance_name, Clock clock,
                           std::vector<std::string> chain, std::shared_ptr<const sdk::Rig> rig)
    : registry_(registry),
      instance_name_(std::move(instance_name)),
      clock_(clock ? std::move(clock) : Clock(steady_now_ns)),
      chain_(std::move(chain)),
      rig_(std::move(rig)) {
  services_.struct_size = sizeof services_;
  services_.api_minor = AVM_ABI_MINOR;
  services_.context = this;
  services_.log = &InstanceHost::log;
  services_.now_ns = &InstanceHost::now_ns;
  services_.create_instance = &InstanceHost::create_instance;
  services_.destroy_instance = &InstanceHost::destroy_instance;
}

void InstanceHost::log(void* context, avm_log_level level, const char* message) {
  const auto* self = static_cast<const InstanceHost*>(context);
  const spdlog::level::level_enum spd = level == AVM_LOG_DEBUG  ? spdlog::level::debug
                                        : level == AVM_LOG_INFO ? spdlog::level::info
                                        : level == AVM_LOG_WARN ? spdlog::level::warn
                                                                : spdlog::level::err;
  spdlog::log(spd, "[{}] {}", self->instance_name_, message != nullptr ? message : "");
}

int64_t InstanceHost::now_ns(void* context) {
  return static_cast<const InstanceHost*>(context)->clock_();
}

avm_status InstanceHost::create_instance(void* context, avm_family family, const char* name,
                                         const avm_param_set* params, avm_instance_ref* out,
                                         avm_error* error) {
  const auto* self = static_cast<const InstanceHost*>(context);
  return sdk::guard(error, [&] {
    if (name == nullptr || out == nullptr) {
      throw sdk::invalid_argument("create_instance: null argument");
    }
    for (const auto& above : self->chain_) {
      if (above != name) {
        continue;
      }
      std::string cycle;
      for (const auto& n : self->chain_) {
        cycle += n + " -> ";
      }
      throw sdk::Error(AVM_ERROR_RUNTIME, "composition cycle: " + cycle + name);
    }
    sdk::ParamSet copy;
    if (params != nullptr) {
      for (size_t i = 0; i < params->count; ++i) {
        copy.set(params->items[i].name ? params->items[i].name : "",
                 sdk::ParamValue::FromView(params->items[i].value));
      }
    }
    InstanceOptions options;
    options.instance_name = self->instance_name_ + "/" + name;
    options.clock = self->clock_;
    options.rig = self->rig_;
    auto* instance = new PluginInstance(
        self->registry_->create_composed(family, name, copy, options, self->chain_));
    out->instance = instance->handle();
    out->table = instance->library().descriptor().family_table;
    out->family = family;
    out->host_handle = instance;
  });
}

void InstanceHost::destroy_instance(void* /*context*/, avm_instance_ref* ref) {
  if (ref == nullptr) {
    return;
  }
  delete static_cast<PluginInstance*>(ref->host_handle);
  *ref = avm_instance_ref{};
}

}  // namespace avm::plugin
