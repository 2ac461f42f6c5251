// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// How a plain (unquoted) YAML scalar reads under the YAML 1.2 core schema: null, bool,
// integer, float or string. yaml-cpp's own conversions accept more (yes/no, 0x1F, "1,000");
// the configuration accepts exactly these forms, so a value means the same in every reader.
#ifndef AVM_FRAMEWORK_CONFIG_SCALAR_SYNTAX_H_
#define AVM_FRAMEWORK_CONFIG_SCALAR_SYNTAX_H_

#include <cstdint>
#include <optional>
#include <string>

namespace avm::config {

// "", "~", "null", "Null", "NULL".
bool is_yaml_null(const std::string& text);
// "true", "True", "TRUE", "false", ...
std::optional<bool> parse_yaml_bool(const std::string& text);
// Decimal integers with an optional sign, within int64.
std::optional<int64_t> parse_yaml_int(const std::string& text);
// Decimal floats ("1.5", "-2", ".5", "1e-3"), ".inf", "-.inf", ".nan" in their three spellings.
std::optional<double> parse_yaml_double(const std::string& text);
// True when the plain scalar reads as a string (not null, bool or number).
bool plain_reads_as_string(const std::string& text);

// The text of a double that reads back as the same double and as a float, never an integer,
// also for YAML 1.1 readers: 0.1, 2.0, 1.0e-07, .inf.
std::string format_yaml_double(double value);
// `text` as a scalar that reads back as this string: plain when that is unambiguous in the
// given context (block or inside a flow collection) and to YAML 1.1 readers (yes, on, ...
// are quoted), otherwise double-quoted with escapes.
std::string format_yaml_string(const std::string& text, bool in_flow);

}  // namespace avm::config

#endif  // AVM_FRAMEWORK_CONFIG_SCALAR_SYNTAX_H_
