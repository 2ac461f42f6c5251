// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Parameter schemas and values on the C++ side (DESIGN.md §3 "Parameters").
//
// A plugin declares its parameters as a list of ParamSpec (name, type, default, range or enum,
// shape, unit, one-line doc). The host validates what a configuration gives against that list
// before create (validate_params, which returns every problem, not the first), and the plugin
// reads values through Params, which falls back to the declared default. Header-only; used by
// both the kernel and plugins so that both sides apply the same rules.
#ifndef AVM_SDK_PARAMS_H_
#define AVM_SDK_PARAMS_H_

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "avm/sdk/status.h"

namespace avm::sdk {

inline const char* param_type_name(uint32_t type) {
  switch (type) {
    case AVM_PARAM_BOOL:
      return "bool";
    case AVM_PARAM_INT64:
      return "integer";
    case AVM_PARAM_DOUBLE:
      return "double";
    case AVM_PARAM_STRING:
      return "string";
    case AVM_PARAM_ENUM:
      return "enum";
    case AVM_PARAM_DOUBLE_ARRAY:
      return "double array";
    case AVM_PARAM_STRING_LIST:
      return "string list";
    case AVM_PARAM_PATH:
      return "path";
  }
  return "unknown type";
}

// An owning parameter value. view() yields the C form, valid while this object lives and is
// not modified (it is rebuilt on every call, so copies are independent).
class ParamValue {
 public:
  ParamValue() = default;
  static ParamValue Bool(bool v) {
    ParamValue p(AVM_PARAM_BOOL);
    p.bool_ = v;
    return p;
  }
  static ParamValue Int(int64_t v) {
    ParamValue p(AVM_PARAM_INT64);
    p.int_ = v;
    return p;
  }
  static ParamValue Double(double v) {
    ParamValue p(AVM_PARAM_DOUBLE);
    p.double_ = v;
    return p;
  }
  static ParamValue String(std::string v) { return Text(AVM_PARAM_STRING, std::move(v)); }
  static ParamValue Enum(std::string v) { return Text(AVM_PARAM_ENUM, std::move(v)); }
  static ParamValue Path(std::string v) { return Text(AVM_PARAM_PATH, std::move(v)); }
  // Row-major rows × cols.
  static ParamValue Array(std::vector<double> data, int32_t rows, int32_t cols) {
    ParamValue p(AVM_PARAM_DOUBLE_ARRAY);
    p.array_ = std::move(data);
    p.rows_ = rows;
    p.cols_ = cols;
    return p;
  }
  static ParamValue StringList(std::vector<std::string> v) {
    ParamValue p(AVM_PARAM_STRING_LIST);
    p.strings_ = std::move(v);
    return p;
  }
  // Deep copy of a C value.
  static ParamValue FromView(const avm_param_value& v) {
    switch (v.type) {
      case AVM_PARAM_BOOL:
        return Bool(v.bool_value != 0);
      case AVM_PARAM_INT64:
        return Int(v.int_value);
      case AVM_PARAM_DOUBLE:
        return Double(v.double_value);
      case AVM_PARAM_STRING:
      case AVM_PARAM_ENUM:
      case AVM_PARAM_PATH:
        return Text(static_cast<avm_param_type>(v.type), v.string_value ? v.string_value : "");
      case AVM_PARAM_DOUBLE_ARRAY: {
        const size_t n = v.array_rows > 0 && v.array_cols > 0
                             ? static_cast<size_t>(v.array_rows) * static_cast<size_t>(v.array_cols)
                             : 0;
        return Array(std::vector<double>(v.array_data, v.array_data + (v.array_data ? n : 0)),
                     v.array_rows, v.array_cols);
      }
      case AVM_PARAM_STRING_LIST: {
        std::vector<std::string> list;
        for (size_t i = 0; i < v.string_count; ++i) {
          list.emplace_back(v.string_list[i] ? v.string_list[i] : "");
        }
        return StringList(std::move(list));
      }
    }
    return ParamValue();
  }

  avm_param_type type() const { return type_; }
  bool as_bool() const { return bool_; }
  int64_t as_int() const { return int_; }
  double as_double() const { return double_; }
  const std::string& as_string() const { return string_; }
  const std::vector<double>& as_array() const { return array_; }
  int32_t rows() const { return rows_; }
  int32_t cols() const { return cols_; }
  const std::vector<std::string>& as_string_list() const { return strings_; }

  avm_param_value view() const {
    avm_param_value v{};
    v.type = type_;
    v.bool_value = bool_ ? 1 : 0;
    v.int_value = int_;
    v.double_value = double_;
    v.string_value = string_.c_str();
    v.array_data = array_.empty() ? nullptr : array_.data();
    v.array_rows = rows_;
    v.array_cols = cols_;
    string_ptrs_.clear();
    for (const auto& s : strings_) {
      string_ptrs_.push_back(s.c_str());
    }
    v.string_list = string_ptrs_.empty() ? nullptr : string_ptrs_.data();
    v.string_count = string_ptrs_.size();
    return v;
  }

  // Human-readable, for --describe and messages: 3.5, true, "text", [1, 2, 3].
  std::string to_string() const {
    switch (type_) {
      case AVM_PARAM_BOOL:
        return bool_ ? "true" : "false";
      case AVM_PARAM_INT64:
        return std::to_string(int_);
      case AVM_PARAM_DOUBLE:
        return format_double(double_);
      case AVM_PARAM_STRING:
      case AVM_PARAM_ENUM:
      case AVM_PARAM_PATH:
        return "\"" + string_ + "\"";
      case AVM_PARAM_DOUBLE_ARRAY: {
        std::string s = "[";
        for (size_t i = 0; i < array_.size(); ++i) {
          s += (i ? ", " : "") + format_double(array_[i]);
        }
        return s + "]";
      }
      case AVM_PARAM_STRING_LIST: {
        std::string s = "[";
        for (size_t i = 0; i < strings_.size(); ++i) {
          s += (i ? ", \"" : "\"") + strings_[i] + "\"";
        }
        return s + "]";
      }
    }
    return "?";
  }

  static std::string format_double(double v) {
    char buf[32];
    if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) {
      std::snprintf(buf, sizeof buf, "%.0f", v);  // 100000, not 1e+05
      return buf;
    }
    std::snprintf(buf, sizeof buf, "%.17g", v);
    // Prefer the shortest representation that round-trips.
    for (int precision = 1; precision < 17; ++precision) {
      char shorter[32];
      std::snprintf(shorter, sizeof shorter, "%.*g", precision, v);
      if (std::strtod(shorter, nullptr) == v) {
        return shorter;
      }
    }
    return buf;
  }

 private:
  explicit ParamValue(avm_param_type type) : type_(type) {}
  static ParamValue Text(avm_param_type type, std::string v) {
    ParamValue p(type);
    p.string_ = std::move(v);
    return p;
  }

  avm_param_type type_ = AVM_PARAM_BOOL;
  bool bool_ = false;
  int64_t int_ = 0;
  double double_ = 0.0;
  std::string string_;
  std::vector<double> array_;
  int32_t rows_ = 0;
  int32_t cols_ = 0;
  std::vector<std::string> strings_;
  mutable std::vector<const char*> string_ptrs_;
};

// One declared parameter. Build with the named constructors and chain range()/unit():
//   ParamSpec::Double("fx", 400.0, "px", "focal length along x").range(1.0, 1e5)
struct ParamSpec {
  std::string name;
  ParamValue default_value;
  bool has_range = false;
  double min_value = 0.0;
  double max_value = 0.0;
  std::vector<std::string> enum_values;
  int32_t shape_rows = 0;  // DOUBLE_ARRAY; -1 = any number of rows
  int32_t shape_cols = 0;
  std::string unit;
  std::string doc;

  avm_param_type type() const { return default_value.type(); }

  static ParamSpec Bool(std::string name, bool def, std::string doc) {
    return Make(std::move(name), ParamValue::Bool(def), "", std::move(doc));
  }
  static ParamSpec Int(std::string name, int64_t def, std::string unit, std::string doc) {
    return Make(std::move(name), ParamValue::Int(def), std::move(unit), std::move(doc));
  }
  static ParamSpec Double(std::string name, double def, std::string unit, std::string doc) {
    return Make(std::move(name), ParamValue::Double(def), std::move(unit), std::move(doc));
  }
  static ParamSpec String(std::string name, std::string def, std::string doc) {
    return Make(std::move(name), ParamValue::String(std::move(def)), "", std::move(doc));
  }
  static ParamSpec Path(std::string name, std::string def, std::string doc) {
    return Make(std::move(name), ParamValue::Path(std::move(def)), "", std::move(doc));
  }
  static ParamSpec Enum(std::string name, std::string def, std::vector<std::string> values,
                        std::string doc) {
    ParamSpec s = Make(std::move(name), ParamValue::Enum(std::move(def)), "", std::move(doc));
    s.enum_values = std::move(values);
    return s;
  }
  // A fixed-shape matrix (rows × cols, row-major) or, with rows = -1, any count of rows.
  static ParamSpec Array(std::string name, int32_t rows, int32_t cols, std::vector<double> def,
                         std::string unit, std::string doc) {
    const int32_t def_rows =
        rows >= 0 ? rows : (cols > 0 ? static_cast<int32_t>(def.size()) / cols : 0);
    ParamSpec s = Make(std::move(name), ParamValue::Array(std::move(def), def_rows, cols),
                       std::move(unit), std::move(doc));
    s.shape_rows = rows;
    s.shape_cols = cols;
    return s;
  }
  static ParamSpec StringList(std::string name, std::vector<std::string> def, std::string doc) {
    return Make(std::move(name), ParamValue::StringList(std::move(def)), "", std::move(doc));
  }
  ParamSpec& range(double lo, double hi) {
    has_range = true;
    min_value = lo;
    max_value = hi;
    return *this;
  }

  static ParamSpec FromView(const avm_param_spec& c) {
    ParamSpec s;
    s.name = c.name ? c.name : "";
    s.default_value = ParamValue::FromView(c.default_value);
    s.has_range = c.has_range != 0;
    s.min_value = c.min_value;
    s.max_value = c.max_value;
    for (size_t i = 0; i < c.enum_count; ++i) {
      s.enum_values.emplace_back(c.enum_values[i]);
    }
    s.shape_rows = c.shape_rows;
    s.shape_cols = c.shape_cols;
    s.unit = c.unit ? c.unit : "";
    s.doc = c.doc ? c.doc : "";
    return s;
  }

  // "double in [1, 1e5] px", "enum {a, b}", "double array 3x3": what a value must be.
  std::string expectation() const {
    std::string e = param_type_name(type());
    if (type() == AVM_PARAM_ENUM) {
      e += " {";
      for (size_t i = 0; i < enum_values.size(); ++i) {
        e += (i ? ", " : "") + enum_values[i];
      }
      e += "}";
    }
    if (type() == AVM_PARAM_DOUBLE_ARRAY) {
      e += " " + (shape_rows < 0 ? std::string("N") : std::to_string(shape_rows)) + "x" +
           std::to_string(shape_cols);
    }
    if (has_range) {
      e += " in [" + ParamValue::format_double(min_value) + ", " +
           ParamValue::format_double(max_value) + "]";
    }
    if (!unit.empty()) {
      e += " [" + unit + "]";
    }
    return e;
  }

 private:
  static ParamSpec Make(std::string name, ParamValue def, std::string unit, std::string doc) {
    ParamSpec s;
    s.name = std::move(name);
    s.default_value = std::move(def);
    s.unit = std::move(unit);
    s.doc = std::move(doc);
    return s;
  }
};

// Checks one value against its spec; returns "" when it conforms, else what is wrong
// ("expected double in [0, 1], got 3").
inline std::string check_param_value(const ParamSpec& spec, const ParamValue& value) {
  const std::string expected = "expected " + spec.expectation();
  // An integer is accepted where a double is declared (YAML writes 2 for 2.0).
  const bool int_for_double = spec.type() == AVM_PARAM_DOUBLE && value.type() == AVM_PARAM_INT64;
  if (value.type() != spec.type() && !int_for_double) {
    return expected + ", got " + param_type_name(value.type()) + " " + value.to_string();
  }
  if (spec.type() == AVM_PARAM_DOUBLE || spec.type() == AVM_PARAM_INT64) {
    const double v = int_for_double || spec.type() == AVM_PARAM_INT64
                         ? static_cast<double>(value.as_int())
                         : value.as_double();
    if (!std::isfinite(v)) {
      return expected + ", got " + value.to_string();
    }
    if (spec.has_range && (v < spec.min_value || v > spec.max_value)) {
      return expected + ", got " + value.to_string();
    }
  }
  if (spec.type() == AVM_PARAM_ENUM) {
    for (const auto& allowed : spec.enum_values) {
      if (allowed == value.as_string()) {
        return "";
      }
    }
    return expected + ", got \"" + value.as_string() + "\"";
  }
  if (spec.type() == AVM_PARAM_DOUBLE_ARRAY) {
    const bool rows_ok = spec.shape_rows < 0 || value.rows() == spec.shape_rows;
    const bool size_ok = value.rows() >= 0 && value.cols() >= 0 &&
                         value.as_array().size() ==
                             static_cast<size_t>(value.rows()) * static_cast<size_t>(value.cols());
    if (!rows_ok || value.cols() != spec.shape_cols || !size_ok) {
      return expected + ", got " + std::to_string(value.rows()) + "x" +
             std::to_string(value.cols());
    }
    for (double v : value.as_array()) {
      if (!std::isfinite(v)) {
        return expected + " of finite values, got " + value.to_string();
      }
    }
  }
  return "";
}

// Every problem with a parameter set against a schema: unknown names, duplicates, wrong
// types, out-of-range values. Each entry reads "parameter 'fx': expected double ..., got ...".
inline std::vector<std::string> validate_params(const std::vector<ParamSpec>& specs,
                                                const avm_param_set* set) {
  std::vector<std::string> problems;
  if (set == nullptr) {
    return problems;
  }
  for (size_t i = 0; i < set->count; ++i) {
    const avm_param& given = set->items[i];
    const std::string name = given.name ? given.name : "";
    for (size_t j = 0; j < i; ++j) {
      if (set->items[j].name && name == set->items[j].name) {
        problems.push_back("parameter '" + name + "': given twice");
      }
    }
    const ParamSpec* spec = nullptr;
    for (const auto& s : specs) {
      if (s.name == name) {
        spec = &s;
      }
    }
    if (spec == nullptr) {
      std::string known;
      for (const auto& s : specs) {
        known += (known.empty() ? "" : ", ") + s.name;
      }
      problems.push_back("parameter '" + name +
                         "': unknown (known: " + (known.empty() ? "none" : known) + ")");
      continue;
    }
    const std::string what = check_param_value(*spec, ParamValue::FromView(given.value));
    if (!what.empty()) {
      problems.push_back("parameter '" + name + "': " + what);
    }
  }
  return problems;
}

// Read access to an instance's parameters; absent ones take the declared default. Getters
// throw Error(AVM_ERROR_INVALID_ARGUMENT) naming the parameter on a name the schema lacks or a
// type mismatch (a programming error in the plugin, reported rather than crashing).
class Params {
 public:
  Params() = default;
  Params(const std::vector<ParamSpec>* specs, const avm_param_set* set) : specs_(specs) {
    if (set == nullptr) {
      return;
    }
    for (size_t i = 0; i < set->count; ++i) {
      names_.emplace_back(set->items[i].name ? set->items[i].name : "");
      values_.push_back(ParamValue::FromView(set->items[i].value));
    }
  }

  const ParamValue& get(const std::string& name) const {
    for (size_t i = 0; i < names_.size(); ++i) {
      if (names_[i] == name) {
        return values_[i];
      }
    }
    if (specs_ != nullptr) {
      for (const auto& s : *specs_) {
        if (s.name == name) {
          return s.default_value;
        }
      }
    }
    throw invalid_argument("parameter '" + name + "': not declared by the plugin");
  }
  bool is_set(const std::string& name) const {
    for (const auto& n : names_) {
      if (n == name) {
        return true;
      }
    }
    return false;
  }
  bool get_bool(const std::string& name) const { return typed(name, AVM_PARAM_BOOL).as_bool(); }
  int64_t get_int(const std::string& name) const { return typed(name, AVM_PARAM_INT64).as_int(); }
  double get_double(const std::string& name) const {
    const ParamValue& v = get(name);
    if (v.type() == AVM_PARAM_INT64) {
      return static_cast<double>(v.as_int());
    }
    return typed(name, AVM_PARAM_DOUBLE).as_double();
  }
  const std::string& get_string(const std::string& name) const {
    const ParamValue& v = get(name);
    if (v.type() != AVM_PARAM_STRING && v.type() != AVM_PARAM_ENUM && v.type() != AVM_PARAM_PATH) {
      throw mismatch(name, AVM_PARAM_STRING, v);
    }
    return v.as_string();
  }
  const std::vector<double>& get_array(const std::string& name) const {
    return typed(name, AVM_PARAM_DOUBLE_ARRAY).as_array();
  }
  const std::vector<std::string>& get_string_list(const std::string& name) const {
    return typed(name, AVM_PARAM_STRING_LIST).as_string_list();
  }

 private:
  const ParamValue& typed(const std::string& name, avm_param_type type) const {
    const ParamValue& v = get(name);
    if (v.type() != type) {
      throw mismatch(name, type, v);
    }
    return v;
  }
  static Error mismatch(const std::string& name, avm_param_type wanted, const ParamValue& v) {
    return invalid_argument("parameter '" + name + "': read as " + param_type_name(wanted) +
                            " but holds " + param_type_name(v.type()));
  }

  const std::vector<ParamSpec>* specs_ = nullptr;
  std::vector<std::string> names_;
  std::vector<ParamValue> values_;
};

// An owning parameter set whose view() can be passed across the boundary.
class ParamSet {
 public:
  ParamSet& set(std::string name, ParamValue value) {
    for (size_t i = 0; i < names_.size(); ++i) {
      if (names_[i] == name) {
        values_[i] = std::move(value);
        return *this;
      }
    }
    names_.push_back(std::move(name));
    values_.push_back(std::move(value));
    return *this;
  }
  size_t size() const { return names_.size(); }
  const std::string& name(size_t i) const { return names_[i]; }
  const ParamValue& value(size_t i) const { return values_[i]; }

  // Valid while this object lives and is not modified.
  const avm_param_set* view() const {
    items_.clear();
    for (size_t i = 0; i < names_.size(); ++i) {
      items_.push_back(avm_param{names_[i].c_str(), values_[i].view()});
    }
    set_.items = items_.empty() ? nullptr : items_.data();
    set_.count = items_.size();
    return &set_;
  }

 private:
  std::vector<std::string> names_;
  std::vector<ParamValue> values_;
  mutable std::vector<avm_param> items_;
  mutable avm_param_set set_{};
};

}  // namespace avm::sdk

#endif  // AVM_SDK_PARAMS_H_
