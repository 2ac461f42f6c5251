// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Loading a library in a forked child, so that a crash inside the plugin's own code (a
// segfault or a throwing static initializer during dlopen) cannot take the host down.
#ifndef AVM_FRAMEWORK_PLUGIN_LOAD_PROBE_H_
#define AVM_FRAMEWORK_PLUGIN_LOAD_PROBE_H_

#include <memory>
#include <string>

#include "avm/sdk/rig.h"

namespace avm::plugin {

struct ProbeOptions {
  // Also create and destroy one instance with default parameters (`avm-slam plugins --check`).
  bool create_with_defaults = false;
  // The rig handed to that instance (avm_create_args::rig); null: none.
  std::shared_ptr<const sdk::Rig> rig;
  // A child that has not answered by then is killed and reported as hung [ms].
  int timeout_ms = 10000;
};

struct ProbeResult {
  bool ok = false;
  std::string reason;  // why not, without the path: "crashed during load (SIGSEGV)"
};

// Loads `path` in a child process with load_plugin_library and reports the outcome; the
// child's stdout and stderr are discarded. Call from a single-threaded point (startup).
ProbeResult probe_library_in_child(const std::string& path, const ProbeOptions& options);

}  // namespace avm::plugin

#endif  // AVM_FRAMEWORK_PLUGIN_LOAD_PROBE_H_
