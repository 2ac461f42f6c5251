// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/app/plugins_command.h"

#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "avm/sdk/family.h"
#include "framework/app/exit_codes.h"
#include "framework/config/registry_plugin_schemas.h"
#include "framework/plugin/plugin_registry.h"
#include "framework/rig/rig_loader.h"
#include "framework/rig/sdk_rig.h"

namespace avm::app {
namespace {

using nlohmann::json;

constexpr char kCheckRig[] = "<built-in>/configs/rigs/sim_garage.yaml";

json params_json(const plugin::PluginInfo& info) {
  json params = json::array();
  for (const auto& p : info.params) {
    json j{{"name", p.name},
           {"type", sdk::param_type_name(p.type())},
           {"expected", p.expectation()},
           {"default", p.default_value.to_string()},
           {"unit", p.unit},
           {"doc", p.doc}};
    if (p.has_range) {
      j["range"] = {p.min_value, p.max_value};
    }
    if (!p.enum_values.empty()) {
      j["values"] = p.enum_values;
    }
    params.push_back(j);
  }
  return params;
}

json plugin_json(const plugin::PluginLibrary& library) {
  const auto& info = library.info();
  return {{"family", sdk::family_name(info.family)},
          {"name", info.name},
          {"version", info.version},
          {"description", info.description},
          {"library", library.path()},
          {"api", std::to_string(AVM_ABI_MAJOR) + "." + std::to_string(info.api_minor)},
          {"fingerprint", info.build_fingerprint}};
}

json registry_json(const plugin::PluginRegistry& registry) {
  json out;
  out["abi"] = std::to_string(AVM_ABI_MAJOR) + "." + std::to_string(AVM_ABI_MINOR);
  out["search_path"] = json::array();
  for (const auto& d : registry.search_dirs()) {
    out["search_path"].push_back({{"path", d.path}, {"origin", d.origin}, {"exists", d.exists}});
  }
  out["plugins"] = json::array();
  for (const auto& p : registry.plugins()) {
    out["plugins"].push_back(plugin_json(p));
  }
  out["refused"] = json::array();
  for (const auto& r : registry.refused()) {
    out["refused"].push_back({{"library", r.path}, {"reason", r.reason}});
  }
  out["shadowed"] = json::array();
  for (const auto& s : registry.shadowed()) {
    out["shadowed"].push_back({{"library", s.path},
                               {"shadowed_by", s.shadowed_by},
                               {"family", sdk::family_name(s.family)},
                               {"name", s.name}});
  }
  return out;
}

void print_listing(const plugin::PluginRegistry& registry) {
  std::cout << "Plugin ABI " << AVM_ABI_MAJOR << "." << AVM_ABI_MINOR << "; search path:\n";
  int index = 1;
  for (const auto& d : registry.search_dirs()) {
    std::cout << "  " << index++ << ". " << d.path << "  (" << d.origin
              << (d.exists ? "" : ", missing") << ")\n";
  }
  std::cout << "\n";
  if (registry.plugins().empty()) {
    std::cout << "No plugins found.\n";
  } else {
    size_t family_w = 6, name_w = 4, version_w = 7;
    for (const auto& p : registry.plugins()) {
      family_w = std::max(family_w, std::string(sdk::family_name(p.info().family)).size());
      name_w = std::max(name_w, p.info().name.size());
      version_w = std::max(version_w, p.info().version.size());
    }
    auto pad = [](const std::string& s, size_t w) {
      return s + std::string(w - s.size() + 2, ' ');
    };
    std::cout << pad("FAMILY", family_w) << pad("NAME", name_w) << pad("VERSION", version_w)
              << "LIBRARY\n";
    for (const auto& p : registry.plugins()) {
      std::cout << pad(sdk::family_name(p.info().family), family_w) << pad(p.info().name, name_w)
                << pad(p.info().version, version_w) << p.path() << "\n"
                << std::string(family_w + 2, ' ') << p.info().build_fingerprint << "\n";
    }
  }
  if (!registry.refused().empty()) {
    std::cout << "\nRefused (" << registry.refused().size() << "):\n";
    for (const auto& r : registry.refused()) {
      std::cout << "  " << r.message() << "\n";
    }
  }
  if (!registry.shadowed().empty()) {
    std::cout << "\nShadowed (" << registry.shadowed().size() << "):\n";
    for (const auto& s : registry.shadowed()) {
      std::cout << "  " << s.message() << "\n";
    }
  }
}

void print_description(const plugin::PluginLibrary& library) {
  const auto& info = library.info();
  std::cout << info.name << " (" << sdk::family_name(info.family) << ") " << info.version << "\n"
            << "  " << info.description << "\n"
            << "  library:     " << library.path() << "\n"
            << "  api:         " << AVM_ABI_MAJOR << "." << info.api_minor << "\n"
            << "  fingerprint: " << info.build_fingerprint << "\n";
  if (info.params.empty()) {
    std::cout << "  parameters:  none\n";
    return;
  }
  std::cout << "  parameters:\n";
  for (const auto& p : info.params) {
    std::cout << "    " << p.name << ": " << p.expectation() << ", default "
              << p.default_value.to_string() << "\n"
              << "        " << p.doc << "\n";
  }
}

}  // namespace

void add_plugins_command(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<PluginsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plugins",
      "List the discovered plugins: family, name, version, library and build fingerprint, and "
      "every refused or shadowed library with its reason.");
  cmd->footer(
      "Search order: --plugin-dir (in order), AVM_PLUGIN_PATH (colon-separated), the "
      "lib/avm-slam/plugins folder beside the executable's bin/, then the install prefix.\n"
      "Each library is first loaded in a child process, so one that crashes is reported, not "
      "fatal.\nExit codes: 0 listed (even with refusals), 2 usage error or --describe of an "
      "unknown name, 1 runtime failure.");
  cmd->add_option("--plugin-dir", options->plugin_dirs,
                  "Search this folder first (repeatable; searched in the order given)");
  cmd->add_option("--describe", options->describe,
                  "Show one plugin's parameters: type, range, unit, default and doc");
  cmd->add_flag("--json", options->json, "Machine-readable output (one JSON object)");
  cmd->add_flag("--check", options->check,
                "Also create and destroy each plugin once with default parameters and the "
                "built-in simulator rig (in a child process); failures are listed as refused");
  cmd->add_flag("--no-probe", options->no_probe,
                "Load libraries directly, without the crash-isolating child process");
  cmd->callback([options, exit_code] { *exit_code = run_plugins_command(*options); });
}

// The rig --check hands each instance: the built-in simulator rig, its camera parameters typed
// by the camera models a first discovery finds; null (with a warning) when it cannot be loaded.
std::shared_ptr<const sdk::Rig> check_rig(plugin::DiscoveryOptions discovery) {
  discovery.check_create = false;
  const plugin::PluginRegistry first = plugin::PluginRegistry::discover(discovery);
  const config::RegistryPluginSchemas schemas(first);
  try {
    return std::make_shared<const sdk::Rig>(
        rig::to_sdk_rig(rig::load_rig(kCheckRig, {}, &schemas).rig));
  } catch (const std::exception& e) {
    std::cerr << "warning: --check creates plugins without a rig: " << e.what() << "\n";
    return nullptr;
  }
}

int run_plugins_command(const PluginsOptions& options) {
  plugin::DiscoveryOptions discovery;
  discovery.plugin_dirs = options.plugin_dirs;
  discovery.probe_in_child = !options.no_probe;
  discovery.check_create = options.check && !options.no_probe;
  if (discovery.check_create) {
    discovery.check_rig = check_rig(discovery);
  }
  const plugin::PluginRegistry registry = plugin::PluginRegistry::discover(discovery);

  if (!options.describe.empty()) {
    const auto found = registry.find_by_name(options.describe);
    if (found.empty()) {
      std::string known;
      for (const auto& p : registry.plugins()) {
        known += (known.empty() ? "" : ", ") + p.info().name;
      }
      std::cerr << "avm-slam plugins: no plugin named '" << options.describe
                << "' (discovered: " << (known.empty() ? "none" : known) << ")\n";
      return kUsage;
    }
    if (options.json) {
      json out = json::array();
      for (const auto* p : found) {
        json j = plugin_json(*p);
        j["parameters"] = params_json(p->info());
        out.push_back(j);
      }
      std::cout << out.dump(2) << "\n";
    } else {
      for (size_t i = 0; i < found.size(); ++i) {
        if (i > 0) {
          std::cout << "\n";
        }
        print_description(*found[i]);
      }
    }
    return kSuccess;
  }
  if (options.json) {
    std::cout << registry_json(registry).dump(2) << "\n";
  } else {
    print_listing(registry);
  }
  return kSuccess;
}

}  // namespace avm::app
