// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/effective_access.h"

#include <stdexcept>

namespace avm::config {
namespace {

const sdk::ParamValue& typed(const DocNode& map, const std::string& key,
                             std::initializer_list<avm_param_type> types) {
  const sdk::ParamValue& v = value_at(map, key);
  for (avm_param_type t : types) {
    if (v.type() == t) {
      return v;
    }
  }
  throw std::logic_error("effective key '" + key + "' holds a " + sdk::param_type_name(v.type()));
}

}  // namespace

const sdk::ParamValue& value_at(const DocNode& map, const std::string& key) {
  const DocNode* node = map.find(key);
  if (node == nullptr || !node->value) {
    throw std::logic_error("effective document has no value '" + key + "'");
  }
  return *node->value;
}

bool bool_at(const DocNode& map, const std::string& key) {
  return typed(map, key, {AVM_PARAM_BOOL}).as_bool();
}

int64_t int_at(const DocNode& map, const std::string& key) {
  return typed(map, key, {AVM_PARAM_INT64}).as_int();
}

double double_at(const DocNode& map, const std::string& key) {
  return typed(map, key, {AVM_PARAM_DOUBLE}).as_double();
}

const std::string& string_at(const DocNode& map, const std::string& key) {
  return typed(map, key, {AVM_PARAM_STRING, AVM_PARAM_ENUM, AVM_PARAM_PATH}).as_string();
}

const std::vector<double>& array_at(const DocNode& map, const std::string& key) {
  return typed(map, key, {AVM_PARAM_DOUBLE_ARRAY}).as_array();
}

const std::vector<std::string>& string_list_at(const DocNode& map, const std::string& key) {
  return typed(map, key, {AVM_PARAM_STRING_LIST}).as_string_list();
}

const DocNode& map_at(const DocNode& map, const std::string& key) {
  const DocNode* node = map.find(key);
  if (node == nullptr || !node->is_map()) {
    throw std::logic_error("effective document has no map '" + key + "'");
  }
  return *node;
}

sdk::ParamSet param_set_of(const DocNode& params) {
  sdk::ParamSet set;
  for (const auto& e : params.entries) {
    if (e.value.value) {
      set.set(e.key, *e.value.value);
    }
  }
  return set;
}

}  // namespace avm::config
