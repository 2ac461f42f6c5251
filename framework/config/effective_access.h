// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Typed reads from a validated, effective document (validator.h), for the loaders that fill
// their options structs from it. Validation guarantees the keys and types, so a mismatch here
// is a programming error (a struct field read under the wrong type or a key the schema lacks)
// and throws std::logic_error naming the key.
#ifndef AVM_FRAMEWORK_CONFIG_EFFECTIVE_ACCESS_H_
#define AVM_FRAMEWORK_CONFIG_EFFECTIVE_ACCESS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "avm/sdk/params.h"
#include "framework/config/document.h"

namespace avm::config {

const sdk::ParamValue& value_at(const DocNode& map, const std::string& key);
bool bool_at(const DocNode& map, const std::string& key);
int64_t int_at(const DocNode& map, const std::string& key);
double double_at(const DocNode& map, const std::string& key);
// STRING, ENUM and PATH values.
const std::string& string_at(const DocNode& map, const std::string& key);
const std::vector<double>& array_at(const DocNode& map, const std::string& key);
const std::vector<std::string>& string_list_at(const DocNode& map, const std::string& key);
// The map under `key`; throws std::logic_error when absent or not a map.
const DocNode& map_at(const DocNode& map, const std::string& key);

// A plugin's parameters (an effective params map) as the set passed to create.
sdk::ParamSet param_set_of(const DocNode& params);

}  // namespace avm::config

#endif  // AVM_FRAMEWORK_CONFIG_EFFECTIVE_ACCESS_H_
