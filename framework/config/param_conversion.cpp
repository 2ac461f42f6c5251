// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/param_conversion.h"

#include <cmath>
#include <utility>

#include "framework/config/scalar_syntax.h"

namespace avm::config {
namespace {

void add(std::vector<Problem>* problems, const DocNode& node, const std::string& key_path,
         std::string message) {
  problems->push_back(Problem{node.location, key_path, std::move(message)});
}

std::optional<double> number_of(const DocNode& node) {
  if (!node.is_scalar() || node.quoted) {
    return std::nullopt;
  }
  if (const auto i = parse_yaml_int(node.scalar)) {
    return static_cast<double>(*i);
  }
  return parse_yaml_double(node.scalar);
}

// A flat list of numbers, or a list of equally long rows of numbers. `cols_hint` > 0
// reshapes a flat list into rows of that many columns when the count divides.
std::optional<sdk::ParamValue> to_array(const DocNode& node, int32_t cols_hint,
                                        const std::string& key_path, const std::string& expected,
                                        std::vector<Problem>* problems) {
  if (!node.is_sequence()) {
    add(problems, node, key_path, expected + ", got " + describe_node(node));
    return std::nullopt;
  }
  const bool rows_given = !node.items.empty() && node.items.front().is_sequence();
  std::vector<double> data;
  bool ok = true;
  size_t cols = 0;
  const auto take = [&](const DocNode& item, const std::string& item_path) {
    const auto v = number_of(item);
    if (v) {
      data.push_back(*v);
    } else {
      add(problems, item, item_path, "expected double, got " + describe_node(item));
      ok = false;
    }
  };
  for (size_t r = 0; r < node.items.size(); ++r) {
    const DocNode& item = node.items[r];
    const std::string item_path = key_path + "[" + std::to_string(r) + "]";
    if (!rows_given) {
      take(item, item_path);
      continue;
    }
    if (!item.is_sequence()) {
      add(problems, item, item_path,
          "expected a row (a list of doubles), got " + describe_node(item));
      ok = false;
      continue;
    }
    if (r == 0) {
      cols = item.items.size();
    }
    if (item.items.size() != cols) {
      add(problems, item, item_path,
          "expected a row of " + std::to_string(cols) + " values like row 0, got " +
              std::to_string(item.items.size()));
      ok = false;
    }
    for (size_t c = 0; c < item.items.size(); ++c) {
      take(item.items[c], item_path + "[" + std::to_string(c) + "]");
    }
  }
  if (!ok) {
    return std::nullopt;
  }
  if (rows_given) {
    return sdk::ParamValue::Array(std::move(data), static_cast<int32_t>(node.items.size()),
                                  static_cast<int32_t>(cols));
  }
  const auto n = static_cast<int32_t>(data.size());
  if (cols_hint > 0 && n % cols_hint == 0) {
    return sdk::ParamValue::Array(std::move(data), n / cols_hint, cols_hint);
  }
  return sdk::ParamValue::Array(std::move(data), n > 0 ? 1 : 0, n);
}

std::optional<sdk::ParamValue> to_string_list(const DocNode& node, const std::string& key_path,
                                              const std::string& expected,
                                              std::vector<Problem>* problems) {
  if (!node.is_sequence()) {
    add(problems, node, key_path, expected + ", got " + describe_node(node));
    return std::nullopt;
  }
  std::vector<std::string> list;
  bool ok = true;
  for (size_t i = 0; i < node.items.size(); ++i) {
    const DocNode& item = node.items[i];
    if (!item.is_scalar()) {
      add(problems, item, key_path + "[" + std::to_string(i) + "]",
          "expected string, got " + describe_node(item));
      ok = false;
      continue;
    }
    list.push_back(item.scalar);
  }
  if (!ok) {
    return std::nullopt;
  }
  return sdk::ParamValue::StringList(std::move(list));
}

// Scalar conversions; nullopt when the node's form does not fit the type.
std::optional<sdk::ParamValue> to_scalar(avm_param_type type, const DocNode& node) {
  const bool plain = node.is_scalar() && !node.quoted;
  switch (type) {
    case AVM_PARAM_BOOL:
      if (plain) {
        if (const auto b = parse_yaml_bool(node.scalar)) {
          return sdk::ParamValue::Bool(*b);
        }
      }
      return std::nullopt;
    case AVM_PARAM_INT64:
      if (plain) {
        if (const auto i = parse_yaml_int(node.scalar)) {
          return sdk::ParamValue::Int(*i);
        }
      }
      return std::nullopt;
    case AVM_PARAM_DOUBLE:
      if (const auto d = number_of(node)) {
        return sdk::ParamValue::Double(*d);
      }
      return std::nullopt;
    case AVM_PARAM_STRING:
    case AVM_PARAM_ENUM:
    case AVM_PARAM_PATH: {
      if (!node.is_scalar() && !node.is_null()) {
        return std::nullopt;
      }
      const std::string text = node.is_null() ? "" : node.scalar;
      if (type == AVM_PARAM_STRING) {
        return sdk::ParamValue::String(text);
      }
      if (type == AVM_PARAM_ENUM) {
        return sdk::ParamValue::Enum(text);
      }
      return sdk::ParamValue::Path(text);
    }
    case AVM_PARAM_DOUBLE_ARRAY:
    case AVM_PARAM_STRING_LIST:
      break;
  }
  return std::nullopt;
}

}  // namespace

std::optional<sdk::ParamValue> convert_value(const sdk::ParamSpec& spec, const DocNode& node,
                                             const std::string& key_path,
                                             std::vector<Problem>* problems) {
  const std::string expected = "expected " + spec.expectation();
  std::optional<sdk::ParamValue> value;
  if (spec.type() == AVM_PARAM_DOUBLE_ARRAY) {
    value = to_array(node, spec.shape_cols, key_path, expected, problems);
    if (!value) {
      return std::nullopt;
    }
  } else if (spec.type() == AVM_PARAM_STRING_LIST) {
    value = to_string_list(node, key_path, expected, problems);
    if (!value) {
      return std::nullopt;
    }
  } else {
    value = to_scalar(spec.type(), node);
    if (!value) {
      add(problems, node, key_path, expected + ", got " + describe_node(node));
      return std::nullopt;
    }
  }
  std::string what = sdk::check_param_value(spec, *value);
  if (what.empty() && spec.type() == AVM_PARAM_DOUBLE_ARRAY && spec.has_range) {
    for (double v : value->as_array()) {
      if (v < spec.min_value || v > spec.max_value) {
        what = expected + ", got " + value->to_string();
      }
    }
  }
  if (!what.empty()) {
    add(problems, node, key_path, what);
    return std::nullopt;
  }
  return value;
}

std::optional<sdk::ParamValue> infer_value(const DocNode& node, const std::string& key_path,
                                           std::vector<Problem>* problems) {
  if (node.is_null()) {
    return sdk::ParamValue::String("");
  }
  if (node.is_scalar()) {
    if (!node.quoted) {
      for (avm_param_type type : {AVM_PARAM_BOOL, AVM_PARAM_INT64, AVM_PARAM_DOUBLE}) {
        if (auto v = to_scalar(type, node)) {
          return v;
        }
      }
    }
    return sdk::ParamValue::String(node.scalar);
  }
  if (node.is_sequence()) {
    const auto is_number = [](const DocNode& n) { return number_of(n).has_value(); };
    bool numbers = true;
    for (const auto& item : node.items) {
      if (item.is_sequence()) {
        for (const auto& x : item.items) {
          numbers = numbers && is_number(x);
        }
      } else {
        numbers = numbers && is_number(item);
      }
    }
    if (numbers && !node.items.empty()) {
      return to_array(node, 0, key_path, "expected a list of doubles", problems);
    }
    return to_string_list(node, key_path, "expected a list", problems);
  }
  add(problems, node, key_path,
      "expected a value (bool, number, string or list), got " + describe_node(node));
  return std::nullopt;
}

bool same_value(const sdk::ParamValue& a, const sdk::ParamValue& b) {
  if (a.type() != b.type()) {
    return false;
  }
  switch (a.type()) {
    case AVM_PARAM_BOOL:
      return a.as_bool() == b.as_bool();
    case AVM_PARAM_INT64:
      return a.as_int() == b.as_int();
    case AVM_PARAM_DOUBLE:
      // Bitwise equal, or both NaN.
      return a.as_double() == b.as_double() ||
             (std::isnan(a.as_double()) && std::isnan(b.as_double()));
    case AVM_PARAM_STRING:
    case AVM_PARAM_ENUM:
    case AVM_PARAM_PATH:
      return a.as_string() == b.as_string();
    case AVM_PARAM_DOUBLE_ARRAY:
      return a.rows() == b.rows() && a.cols() == b.cols() && a.as_array() == b.as_array();
    case AVM_PARAM_STRING_LIST:
      return a.as_string_list() == b.as_string_list();
  }
  return false;
}

bool same_params(const sdk::ParamSet& a, const sdk::ParamSet& b) {
  if (a.size() != b.size()) {
    return false;
  }
  for (size_t i = 0; i < a.size(); ++i) {
    if (a.name(i) != b.name(i) || !same_value(a.value(i), b.value(i))) {
      return false;
    }
  }
  return true;
}

}  // namespace avm::config
