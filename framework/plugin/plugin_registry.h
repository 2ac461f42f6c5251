// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// PluginRegistry: discovers plugin libraries, refuses bad ones with one line each, and creates
// instances (DESIGN.md §3 "Loading", "Discovery order").
//
// Discovery order: the explicit directories (--plugin-dir, then the config's plugin_dirs),
// then AVM_PLUGIN_PATH (colon-separated), then <executable dir>/../lib/avm-slam/plugins (so a
// build-tree binary finds the build-tree plugins), then <install prefix>/lib/avm-slam/plugins.
// In each directory the *.so files are taken in name order. A (family, name) found again in
// the same directory is refused as a duplicate; found again in a later directory it is
// shadowed (a warning) and the first one wins. A refused library never stops discovery.
//
// Thread-safety: discover() once at startup (it may fork); afterwards const methods may be
// called from any thread.
#ifndef AVM_FRAMEWORK_PLUGIN_PLUGIN_REGISTRY_H_
#define AVM_FRAMEWORK_PLUGIN_PLUGIN_REGISTRY_H_

#include <memory>
#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "avm/sdk/params.h"
#include "avm/sdk/rig.h"
#include "framework/plugin/instance_host.h"
#include "framework/plugin/plugin_instance.h"
#include "framework/plugin/plugin_library.h"

namespace avm::plugin {

struct DiscoveryOptions {
  std::vector<std::string> plugin_dirs;  // searched first, in this order
  bool use_environment = true;           // AVM_PLUGIN_PATH
  bool use_executable_dir = true;        // <exe dir>/../lib/avm-slam/plugins
  bool use_install_prefix = true;        // <prefix>/lib/avm-slam/plugins
  // Load each library in a forked child first, so a crash in its initializers is reported
  // ("crashed during load (SIGSEGV)") instead of killing the host.
  bool probe_in_child = true;
  // With probing: also create and destroy one instance with default parameters in the child.
  bool check_create = false;
  // The rig those instances get (a perception plugin needs cameras and a BEV); null: none.
  std::shared_ptr<const sdk::Rig> check_rig;
  int probe_timeout_ms = 10000;  // [ms]
};

struct SearchDir {
  std::string path;
  std::string origin;  // "--plugin-dir", "AVM_PLUGIN_PATH", "executable", "install prefix"
  bool exists = false;
};

struct Refusal {
  std::string path;
  std::string reason;
  std::string message() const { return path + ": " + reason; }
};

struct Shadowing {
  std::string path;         // the library not used
  std::string shadowed_by;  // the one found earlier
  avm_family family{};
  std::string name;
  std::string message() const;
};

struct InstanceOptions {
  std::string instance_name;  // e.g. "cameras.front", for log lines and messages
  int thread_budget = 1;
  Clock clock;  // default: steady clock
  // The run's rig, handed to the instance at create (avm_create_args::rig) and to the
  // instances it composes; null: none.
  std::shared_ptr<const sdk::Rig> rig;
};

class PluginRegistry {
 public:
  static PluginRegistry discover(const DiscoveryOptions& options);

  const std::vector<SearchDir>& search_dirs() const { return search_dirs_; }
  const std::vector<PluginLibrary>& plugins() const { return plugins_; }
  const std::vector<Refusal>& refused() const { return refused_; }
  const std::vector<Shadowing>& shadowed() const { return shadowed_; }

  // Null when no plugin of that family and name was discovered.
  const PluginLibrary* find(avm_family family, const std::string& name) const;
  std::vector<const PluginLibrary*> find_by_name(const std::string& name) const;

  // Creates an instance; throws sdk::Error naming the plugin, its library and the cause
  // ("unknown plugin", every bad parameter, "create failed: ...", "exception inside the
  // plugin during create: ...").
  PluginInstance create(avm_family family, const std::string& name, const sdk::ParamSet& params,
                        const InstanceOptions& options = {}) const;

  // As create(), for an instance composed by the plugins named in `chain` (InstanceHost).
  PluginInstance create_composed(avm_family family, const std::string& name,
                                 const sdk::ParamSet& params, const InstanceOptions& options,
                                 const std::vector<std::string>& chain) const;

 private:
  void scan_directory(const SearchDir& dir, const DiscoveryOptions& options);

  std::vector<SearchDir> search_dirs_;
  std::vector<PluginLibrary> plugins_;
  std::vector<Refusal> refused_;
  std::vector<Shadowing> shadowed_;
};

// The directory searched next to the executable and under the install prefix.
std::string executable_plugin_dir();
std::string install_prefix_plugin_dir();

}  // namespace avm::plugin

#endif  // AVM_FRAMEWORK_PLUGIN_PLUGIN_REGISTRY_H_
