// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// One plugin library loaded into this process, its descriptor checked (DESIGN.md §3).
#ifndef AVM_FRAMEWORK_PLUGIN_PLUGIN_LIBRARY_H_
#define AVM_FRAMEWORK_PLUGIN_PLUGIN_LIBRARY_H_

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "avm/sdk/abi.h"
#include "avm/sdk/params.h"

namespace boost::dll {
class shared_library;
}

namespace avm::plugin {

// How many ABI majors above its own the host looks for, to tell "built for ABI N" from
// "not a plugin".
inline constexpr int kAbiMajorsProbedAbove = 8;

// What a descriptor says, copied into host-owned memory.
struct PluginInfo {
  avm_family family{};
  std::string name;
  std::string version;
  std::string description;
  std::string build_fingerprint;
  uint32_t api_minor = 0;  // the minor the library implements (its family table's)
  std::vector<sdk::ParamSpec> params;
};

// A loaded, checked library. Copies share the library, which stays mapped while any copy or
// any instance created from it lives (and, by DESIGN §3, until the process ends).
class PluginLibrary {
 public:
  const std::string& path() const { return path_; }
  const PluginInfo& info() const { return info_; }
  const avm_plugin_descriptor& descriptor() const { return *descriptor_; }
  const avm_table_common& table() const {
    return *static_cast<const avm_table_common*>(descriptor_->family_table);
  }

 private:
  friend std::variant<PluginLibrary, std::string> load_plugin_library(const std::string& path);
  std::string path_;
  std::shared_ptr<boost::dll::shared_library> library_;
  const avm_plugin_descriptor* descriptor_ = nullptr;
  PluginInfo info_;
};

// The first file-path parameter without a default (a plugin that needs it cannot be created
// with defaults, e.g. a dataset reader's folder), or "" when every parameter has a default.
std::string required_path_parameter(const PluginInfo& info);

// Loads `path` with RTLD_NOW | RTLD_LOCAL through Boost.DLL and checks it: ELF for this
// machine, the query symbol of this host's ABI major, the descriptor and family table sizes
// against their declared minors, a known family, a usable name. Returns the library, or the
// one-line reason it was refused (without the path; callers prefix it). Never throws for a bad
// library; a crash inside the library's own initializers is not caught here (see
// probe_library_in_child).
std::variant<PluginLibrary, std::string> load_plugin_library(const std::string& path);

// The smallest size a family table declaring `api_minor` must have, in bytes; 0 for an
// unknown family. Minors above the host's require the host's full table.
size_t required_table_size(avm_family family, uint32_t api_minor);

}  // namespace avm::plugin

#endif  // AVM_FRAMEWORK_PLUGIN_PLUGIN_LIBRARY_H_
