// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Checks a parsed document against a schema (schema.h) and builds the effective document.
//
// Every problem is collected, none stops the walk: unknown keys (with the nearest known one),
// keys given twice, wrong types, values out of range, unknown enum values, missing required
// keys, unknown plugins (listing the available ones), unknown or bad plugin parameters
// (checked against the plugin's declared ParamSpec list). Each problem carries the node's
// location and its key path; they come back sorted into reading order.
//
// The effective document has the schema's keys in schema order, each leaf typed (its
// `value` set), every absent key with a default filled in (`defaulted`), plugin parameters in
// the plugin's declaration order with its defaults filled in, and relative paths resolved.
#ifndef AVM_FRAMEWORK_CONFIG_VALIDATOR_H_
#define AVM_FRAMEWORK_CONFIG_VALIDATOR_H_

#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "framework/config/document.h"
#include "framework/config/plugin_schemas.h"
#include "framework/config/problem.h"
#include "framework/config/schema.h"

namespace avm::config {

struct ValidationContext {
  // Null: plugin names are not checked and parameter types are inferred from the YAML.
  const PluginSchemas* schemas = nullptr;
  std::string base_dir;     // PathBase::kFile paths resolve against it (and plugin paths)
  std::string working_dir;  // PathBase::kWorkingDirectory paths resolve against it
  // Unknown plugins of these families are warnings instead of problems; their parameters are
  // kept with inferred types (the plugin checks them when it is created).
  std::vector<avm_family> lenient_families;
};

struct ValidationResult {
  DocNode effective;              // complete when problems is empty; else what could be checked
  std::vector<Problem> problems;  // sorted (sort_problems)
  std::vector<Problem> warnings;
};

// `schema` is the root section; `root` the parsed document (null reads as an empty map).
ValidationResult validate_document(const DocNode& root, const Field& schema,
                                   const ValidationContext& context);

// The key path of item `index` of a record list at `list_path`: "cameras.front" when the item
// has a plain `record_key` scalar of letters, digits, '_' and '-', else "cameras[2]".
std::string record_path(const std::string& list_path, const DocNode& item, size_t index,
                        const std::string& record_key);

}  // namespace avm::config

#endif  // AVM_FRAMEWORK_CONFIG_VALIDATOR_H_
