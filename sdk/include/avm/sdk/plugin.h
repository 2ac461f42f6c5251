// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The base of every C++ plugin and its view of the host.
//
// A plugin class derives from one family base (CameraModelPlugin, StitcherPlugin, ...), which
// derives from Plugin. Its constructor takes a `const PluginContext&` and throws on bad
// configuration; its static `info()` returns the PluginInfo (name, version, description,
// parameters). AVM_REGISTER_PLUGIN(Class) in one .cpp turns that into the library's C
// descriptor and table (register.h).
#ifndef AVM_SDK_PLUGIN_H_
#define AVM_SDK_PLUGIN_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "avm/sdk/abi.h"
#include "avm/sdk/params.h"
#include "avm/sdk/rig.h"
#include "avm/sdk/status.h"

namespace avm::sdk {

// What a plugin tells about itself; becomes the descriptor.
struct PluginInfo {
  std::string name;         // unique within the family; what configurations name
  std::string version;      // the plugin's own version, "1.0.0"
  std::string description;  // one line
  std::vector<ParamSpec> params;
};

// An instance of another plugin created through the host (composition). Owns the instance:
// destroys it through the host when it goes out of scope. Wrap it in the family's client
// (clients.h) to call it.
class HostInstance {
 public:
  HostInstance() = default;
  HostInstance(const avm_host_services* host, avm_instance_ref ref) : host_(host), ref_(ref) {}
  HostInstance(const HostInstance&) = delete;
  HostInstance& operator=(const HostInstance&) = delete;
  HostInstance(HostInstance&& other) noexcept { *this = std::move(other); }
  HostInstance& operator=(HostInstance&& other) noexcept {
    reset();
    host_ = other.host_;
    ref_ = other.ref_;
    other.host_ = nullptr;
    other.ref_ = avm_instance_ref{};
    return *this;
  }
  ~HostInstance() { reset(); }

  avm_instance* instance() const { return ref_.instance; }
  const void* table() const { return ref_.table; }
  uint32_t family() const { return ref_.family; }  // avm_family
  explicit operator bool() const { return ref_.instance != nullptr; }

 private:
  void reset() {
    if (host_ != nullptr && ref_.instance != nullptr) {
      host_->destroy_instance(host_->context, &ref_);
    }
    ref_ = avm_instance_ref{};
  }
  const avm_host_services* host_ = nullptr;
  avm_instance_ref ref_{};
};

// The host as a plugin sees it: logging, the clock, and composition.
class Host {
 public:
  explicit Host(const avm_host_services* services) : services_(services) {}

  void log(avm_log_level level, const std::string& message) const {
    if (services_ != nullptr && services_->log != nullptr) {
      services_->log(services_->context, level, message.c_str());
    }
  }
  void debug(const std::string& m) const { log(AVM_LOG_DEBUG, m); }
  void info(const std::string& m) const { log(AVM_LOG_INFO, m); }
  void warn(const std::string& m) const { log(AVM_LOG_WARN, m); }
  void error(const std::string& m) const { log(AVM_LOG_ERROR, m); }

  // Data time offline, steady time in real-time mode [ns]; 0 when the host has no clock.
  int64_t now_ns() const {
    return services_ != nullptr && services_->now_ns != nullptr
               ? services_->now_ns(services_->context)
               : 0;
  }

  // Creates an instance of plugin `name` of `family`; throws Error naming the plugin when the
  // host cannot (unknown name, bad parameters, create failure).
  HostInstance create(avm_family family, const std::string& name,
                      const ParamSet& params = ParamSet()) const {
    if (services_ == nullptr || services_->create_instance == nullptr) {
      throw Error(AVM_ERROR_UNSUPPORTED, "the host offers no create_instance");
    }
    avm_instance_ref ref{};
    avm_error error{};
    const avm_status status = services_->create_instance(services_->context, family, name.c_str(),
                                                         params.view(), &ref, &error);
    throw_on_error(status, error, "creating plugin '" + name + "'");
    return HostInstance(services_, ref);
  }

  const avm_host_services* services() const { return services_; }

 private:
  const avm_host_services* services_;
};

// Everything an instance is given at create.
class PluginContext {
 public:
  PluginContext(const avm_create_args* args, const std::vector<ParamSpec>* specs)
      : host_(args->host),
        params_(specs, args->params),
        thread_budget_(args->thread_budget > 0 ? args->thread_budget : 1),
        instance_name_(args->instance_name ? args->instance_name : "") {
    // A host of API minor < 3 passes a shorter struct without the rig.
    if (args->struct_size >= offsetof(avm_create_args, rig) + sizeof(args->rig) &&
        args->rig != nullptr) {
      rig_ = Rig::FromView(*args->rig);
    }
  }

  const Host& host() const { return host_; }
  const Params& params() const { return params_; }
  // Threads the instance may use internally (≥ 1).
  int thread_budget() const { return thread_budget_; }
  // The configuration path of the instance, e.g. "cameras.front"; for messages.
  const std::string& instance_name() const { return instance_name_; }
  // The run's rig (a copy); null when the host has none (`avm-slam plugins --check`, a host of
  // API minor < 3). A plugin that cannot work without one throws a clear error at create.
  const Rig* rig() const { return rig_ ? &*rig_ : nullptr; }

 private:
  Host host_;
  Params params_;
  int thread_budget_;
  std::string instance_name_;
  std::optional<Rig> rig_;
};

class Plugin {
 public:
  explicit Plugin(const PluginContext& context) : context_(context) {}
  Plugin(const Plugin&) = delete;
  Plugin& operator=(const Plugin&) = delete;
  virtual ~Plugin() = default;

 protected:
  const Host& host() const { return context_.host(); }
  const Params& params() const { return context_.params(); }
  const PluginContext& context() const { return context_; }
  const Rig* rig() const { return context_.rig(); }

 private:
  PluginContext context_;
};

// How a family base class's trampolines reach the object behind an opaque handle.
inline Plugin* plugin_of(avm_instance* instance) { return reinterpret_cast<Plugin*>(instance); }
template <typename Family>
Family& family_of(avm_instance* instance) {
  return *static_cast<Family*>(plugin_of(instance));
}

}  // namespace avm::sdk

#endif  // AVM_SDK_PLUGIN_H_
