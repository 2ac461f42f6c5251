// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The declared shape of a configuration file: a tree of fields whose leaves are
// sdk::ParamSpec, the same declarations plugins use for their parameters, so one set of type
// rules, range checks and descriptions serves the kernel's keys and every plugin's.
//
// Kinds:
//   kValue         a leaf typed by `spec` (bool, integer, double, string, enum, path, double
//                  array with shape, string list; a string list may hold paths)
//   kSection       a map of named fields
//   kRecords       a list of maps of `fields` (classes, cameras), each named by `record_key`
//   kPluginName    a plugin of `family` ("" = the stage is off when `plugin_optional`)
//   kPluginParams  the parameters of the plugin named by the sibling `plugin_field`, typed by
//                  that plugin's declared ParamSpec list
//   kFreeMap       any keys and values, kept as given (rig overrides)
#ifndef AVM_FRAMEWORK_CONFIG_SCHEMA_H_
#define AVM_FRAMEWORK_CONFIG_SCHEMA_H_

#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "avm/sdk/params.h"

namespace avm::config {

enum class FieldKind { kValue, kSection, kRecords, kPluginName, kPluginParams, kFreeMap };

enum class Presence {
  kDefault,   // absent: filled from the default
  kRequired,  // absent: a problem
  kOptional,  // absent: stays absent (a section whose presence means something)
};

// What a relative path in a kValue of type PATH (or a path list) is resolved against.
enum class PathBase { kFile, kWorkingDirectory };

struct Field {
  FieldKind kind = FieldKind::kValue;
  std::string name;
  std::string doc;  // one line
  Presence presence = Presence::kDefault;

  sdk::ParamSpec spec;           // kValue
  bool items_are_paths = false;  // kValue of type STRING_LIST
  PathBase path_base = PathBase::kFile;

  std::vector<Field> fields;               // kSection; kRecords: each item's fields
  std::string record_key;                  // kRecords: names an item in key paths
  std::vector<std::string> unique_fields;  // kRecords: no two items may share these
  size_t min_items = 0;                    // kRecords
  std::string default_yaml;                // kRecords: the list taken when absent

  avm_family family{};          // kPluginName
  bool plugin_optional = true;  // kPluginName: may be "" (stage off)
  std::string plugin_field;     // kPluginParams

  const Field* child(const std::string& child_name) const;
  std::vector<std::string> child_names() const;
};

Field value_field(sdk::ParamSpec spec, Presence presence = Presence::kDefault);
// A list of folder or file paths, each resolved against `base`.
Field path_list_field(std::string name, std::string doc, PathBase base);
Field section_field(std::string name, std::string doc, std::vector<Field> fields,
                    Presence presence = Presence::kDefault);
Field records_field(std::string name, std::string doc, std::vector<Field> fields,
                    std::string record_key, std::vector<std::string> unique_fields,
                    size_t min_items, std::string default_yaml,
                    Presence presence = Presence::kDefault);
Field plugin_name_field(std::string name, avm_family family, std::string doc, bool optional);
Field plugin_params_field(std::string name, std::string plugin_field, std::string doc);
// {plugin: <name of a `family` plugin, "" = off>, params: {...}}
Field plugin_slot_field(std::string name, avm_family family, std::string doc);
Field free_map_field(std::string name, std::string doc);

// Every key path of the tree, for documentation and its completeness test: "runtime.strict",
// "classes[].id", "frontend.matcher.params".
std::vector<std::string> schema_key_paths(const Field& root);

// One line per key: "init.timeout_s: double in [0.1, 3600] [s], default 5: ...".
std::string describe_schema(const Field& root);

}  // namespace avm::config

#endif  // AVM_FRAMEWORK_CONFIG_SCHEMA_H_
