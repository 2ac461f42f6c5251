// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Loading and checking a rig file (DESIGN.md §4) with the configuration's machinery: every
// problem at once in a config::ConfigError, each `file:line:col: key.path: message`.
//
//   const config::Config& c = loaded_config.config;
//   LoadedRig rig = load_rig(c.rig.file, c.rig.overrides, &schemas, {});
//
// Beyond the keys' own types and ranges it checks: camera names unique and usable as frame
// names; each pose either {translation, rpy_deg} or a rigid {matrix}; base_link inside the
// BEV; each camera's model known (with its parameters checked against the model's schema);
// an image size given in the model's parameters agrees with the camera's width and height,
// which are filled into the model's parameters where its schema declares them.
#ifndef AVM_FRAMEWORK_RIG_RIG_LOADER_H_
#define AVM_FRAMEWORK_RIG_RIG_LOADER_H_

#include <string>
#include <vector>

#include "framework/config/document.h"
#include "framework/config/override.h"
#include "framework/config/plugin_schemas.h"
#include "framework/config/problem.h"
#include "framework/rig/rig.h"

namespace avm::rig {

struct RigLoadOptions {
  // A camera model the schema lookup does not know: false → an "unknown camera_model plugin"
  // problem; true → a warning, its parameters kept with types inferred from the YAML (the
  // plugin checks them when the kernel creates it). For rigs naming models not built yet.
  bool accept_unknown_camera_models = false;
};

struct LoadedRig {
  Rig rig;
  std::string file;                       // as messages name it
  config::DocNode effective;              // what print_rig writes
  std::vector<config::Problem> warnings;  // e.g. unknown camera models accepted
};

// `overrides` are single rig keys (config::Config::rig.overrides, or config::parse_override
// results), applied before validation; their problems name them. `schemas` null: camera
// models are not checked at all. Built-in rigs are "<built-in>/configs/rigs/<name>.yaml".
LoadedRig load_rig(const std::string& path, const std::vector<config::Override>& overrides,
                   const config::PluginSchemas* schemas, const RigLoadOptions& options = {});

LoadedRig load_rig_text(const std::string& text, const std::string& file,
                        const std::vector<config::Override>& overrides,
                        const config::PluginSchemas* schemas, const RigLoadOptions& options = {});

// The effective rig as YAML (the run directory's copy); loading it gives the same rig.
std::string print_rig(const LoadedRig& loaded);

}  // namespace avm::rig

#endif  // AVM_FRAMEWORK_RIG_RIG_LOADER_H_
