// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/plugin/plugin_registry.h"

#include <unistd.h>

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>

#include "avm/sdk/family.h"
#include "avm/sdk/status.h"
#include "framework/plugin/load_probe.h"

namespace avm::plugin {
namespace fs = std::filesystem;

std::string Shadowing::message() const {
  return path + ": " + sdk::family_name(family) + " plugin '" + name + "' is shadowed by " +
         shadowed_by + " (found earlier in the search order)";
}

std::string executable_plugin_dir() {
  boost::dll::fs::error_code ec;
  const auto exe = boost::dll::program_location(ec);
  if (ec) {
    return "";
  }
  return (fs::path(exe.string()).parent_path() / ".." / AVM_PLUGIN_RELDIR).lexically_normal();
}

std::string install_prefix_plugin_dir() {
  return (fs::path(AVM_INSTALL_PREFIX) / AVM_PLUGIN_RELDIR).lexically_normal();
}

PluginRegistry PluginRegistry::discover(const DiscoveryOptions& options) {
  PluginRegistry registry;
  std::vector<SearchDir> dirs;
  for (const auto& d : options.plugin_dirs) {
    dirs.push_back({d, "--plugin-dir", false});
  }
  if (options.use_environment) {
    if (const char* env = std::getenv("AVM_PLUGIN_PATH"); env != nullptr) {
      std::stringstream list(env);
      std::string item;
      while (std::getline(list, item, ':')) {
        if (!item.empty()) {
          dirs.push_back({item, "AVM_PLUGIN_PATH", false});
        }
      }
    }
  }
  if (options.use_executable_dir) {
    dirs.push_back({executable_plugin_dir(), "executable", false});
  }
  if (options.use_install_prefix) {
    dirs.push_back({install_prefix_plugin_dir(), "install prefix", false});
  }

  std::set<std::string> seen;  // the same directory reached twice is scanned once
  for (auto& dir : dirs) {
    if (dir.path.empty()) {
      continue;
    }
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(dir.path, ec);
    dir.exists = fs::is_directory(dir.path, ec);
    if (!seen.insert(ec ? dir.path : canonical.string()).second) {
      continue;
    }
    registry.search_dirs_.push_back(dir);
    if (dir.exists) {
      registry.scan_directory(dir, options);
    }
  }
  return registry;
}

void PluginRegistry::scan_directory(const SearchDir& dir, const DiscoveryOptions& options) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir.path, ec)) {
    if (entry.path().extension() == ".so" && !entry.is_directory()) {
      files.push_back(entry.path());
    }
  }
  if (ec) {
    refused_.push_back({dir.path, "cannot list directory: " + ec.message()});
    return;
  }
  std::sort(files.begin(), files.end());
  const size_t first_of_dir = plugins_.size();
  for (const auto& file : files) {
    const std::string path = file.string();
    if (options.probe_in_child) {
      ProbeOptions probe;
      probe.create_with_defaults = options.check_create;
      probe.rig = options.check_rig;
      probe.timeout_ms = options.probe_timeout_ms;
      if (ProbeResult r = probe_library_in_child(path, probe); !r.ok) {
        refused_.push_back({path, r.reason});
        continue;
      }
    }
    auto loaded = load_plugin_library(path);
    if (auto* reason = std::get_if<std::string>(&loaded)) {
      refused_.push_back({path, *reason});
      continue;
    }
    PluginLibrary& library = std::get<PluginLibrary>(loaded);
    const PluginInfo& info = library.info();
    const auto earlier =
        std::find_if(plugins_.begin(), plugins_.end(), [&](const PluginLibrary& p) {
          return p.info().family == info.family && p.info().name == info.name;
        });
    if (earlier != plugins_.end()) {
      if (static_cast<size_t>(earlier - plugins_.begin()) >= first_of_dir) {
        refused_.push_back({path, std::string("duplicate ") + sdk::family_name(info.family) +
                                      " plugin name '" + info.name + "' in " + dir.path +
                                      " (also provided by " + earlier->path() + ")"});
      } else {
        shadowed_.push_back({path, earlier->path(), info.family, info.name});
      }
      continue;
    }
    plugins_.push_back(std::move(library));
  }
}

const PluginLibrary* PluginRegistry::find(avm_family family, const std::string& name) const {
  for (const auto& p : plugins_) {
    if (p.info().family == family && p.info().name == name) {
      return &p;
    }
  }
  return nullptr;
}

std::vector<const PluginLibrary*> PluginRegistry::find_by_name(const std::string& name) const {
  std::vector<const PluginLibrary*> found;
  for (const auto& p : plugins_) {
    if (p.info().name == name) {
      found.push_back(&p);
    }
  }
  return found;
}

PluginInstance PluginRegistry::create(avm_family family, const std::string& name,
                                      const sdk::ParamSet& params,
                                      const InstanceOptions& options) const {
  return create_composed(family, name, params, options, {});
}

PluginInstance PluginRegistry::create_composed(avm_family family, const std::string& name,
                                               const sdk::ParamSet& params,
                                               const InstanceOptions& options,
                                               const std::vector<std::string>& chain) const {
  const char* family_name = sdk::family_name(family);
  if (family_name == nullptr) {
    throw sdk::invalid_argument("unknown plugin family " +
                                std::to_string(static_cast<int>(family)));
  }
  const PluginLibrary* library = find(family, name);
  if (library == nullptr) {
    std::string available;
    for (const auto& p : plugins_) {
      if (p.info().family == family) {
        available += (available.empty() ? "" : ", ") + p.info().name;
      }
    }
    throw sdk::invalid_argument(std::string("no ") + family_name + " plugin named '" + name +
                                "' (available: " + (available.empty() ? "none" : available) + ")");
  }
  const std::string who = std::string(family_name) + " '" + name + "' (" + library->path() + ")";
  const std::vector<std::string> problems =
      sdk::validate_params(library->info().params, params.view());
  if (!problems.empty()) {
    std::string message = who + ": ";
    for (size_t i = 0; i < problems.size(); ++i) {
      message += (i ? "; " : "") + problems[i];
    }
    throw sdk::invalid_argument(message);
  }

  std::vector<std::string> own_chain = chain;
  own_chain.push_back(name);
  auto host = std::make_unique<InstanceHost>(
      this, options.instance_name.empty() ? name : options.instance_name, options.clock,
      std::move(own_chain), options.rig);
  // Heap-held so that the views handed to the plugin stay put for the instance's life.
  auto owned = std::make_unique<sdk::ParamSet>(params);
  avm_create_args args{};
  args.struct_size = sizeof args;
  args.api_minor = AVM_ABI_MINOR;
  args.host = host->services();
  args.params = owned->view();
  args.thread_budget = std::max(1, options.thread_budget);
  args.instance_name = host->instance_name().c_str();
  // A copy: view() fills caches, and one rig may be shared by instances created on other threads.
  const std::optional<sdk::Rig> rig =
      options.rig ? std::optional<sdk::Rig>(*options.rig) : std::nullopt;
  args.rig = rig ? rig->view() : nullptr;
  avm_instance* instance = nullptr;
  avm_error error{};
  avm_status status = AVM_OK;
  try {
    status = library->table().create(&args, &instance, &error);
  } catch (...) {
    // Only a plugin written without the SDK's base classes can let one through.
    throw sdk::Error(AVM_ERROR_EXCEPTION,
                     who + ": exception inside the plugin escaped create (C boundary)");
  }
  if (status == AVM_ERROR_EXCEPTION) {
    throw sdk::Error(status, who + ": exception inside the plugin during create: " + error.message);
  }
  if (status != AVM_OK) {
    throw sdk::Error(status, who + ": create failed: " +
                                 (error.message[0] ? error.message : sdk::status_name(status)));
  }
  if (instance == nullptr) {
    throw sdk::Error(AVM_ERROR_RUNTIME, who + ": create returned no instance");
  }
  return PluginInstance(*library, std::move(owned), std::move(host), instance);
}

}  // namespace avm::plugin
