// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/scalar_syntax.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "avm/sdk/params.h"

namespace avm::config {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool one_of(const std::string& text, std::initializer_list<const char*> spellings) {
  for (const char* s : spellings) {
    if (text == s) {
      return true;
    }
  }
  return false;
}

// [-+]? ( \. [0-9]+ | [0-9]+ ( \. [0-9]* )? ) ( [eE] [-+]? [0-9]+ )?
bool is_decimal_float(const std::string& t) {
  size_t i = 0;
  if (i < t.size() && (t[i] == '-' || t[i] == '+')) {
    ++i;
  }
  size_t digits = 0;
  while (i < t.size() && is_digit(t[i])) {
    ++i;
    ++digits;
  }
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && is_digit(t[i])) {
      ++i;
      ++digits;
    }
  }
  if (digits == 0) {
    return false;
  }
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '-' || t[i] == '+')) {
      ++i;
    }
    size_t exp_digits = 0;
    while (i < t.size() && is_digit(t[i])) {
      ++i;
      ++exp_digits;
    }
    if (exp_digits == 0) {
      return false;
    }
  }
  return i == t.size();
}

}  // namespace

bool is_yaml_null(const std::string& text) {
  return one_of(text, {"", "~", "null", "Null", "NULL"});
}

std::optional<bool> parse_yaml_bool(const std::string& text) {
  if (one_of(text, {"true", "True", "TRUE"})) {
    return true;
  }
  if (one_of(text, {"false", "False", "FALSE"})) {
    return false;
  }
  return std::nullopt;
}

std::optional<int64_t> parse_yaml_int(const std::string& text) {
  size_t i = (!text.empty() && (text[0] == '-' || text[0] == '+')) ? 1 : 0;
  if (i == text.size()) {
    return std::nullopt;
  }
  for (size_t j = i; j < text.size(); ++j) {
    if (!is_digit(text[j])) {
      return std::nullopt;
    }
  }
  errno = 0;
  const long long v = std::strtoll(text.c_str(), nullptr, 10);
  if (errno == ERANGE) {
    return std::nullopt;
  }
  return static_cast<int64_t>(v);
}

std::optional<double> parse_yaml_double(const std::string& text) {
  if (one_of(text, {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"})) {
    return std::numeric_limits<double>::infinity();
  }
  if (one_of(text, {"-.inf", "-.Inf", "-.INF"})) {
    return -std::numeric_limits<double>::infinity();
  }
  if (one_of(text, {".nan", ".NaN", ".NAN"})) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (!is_decimal_float(text)) {
    return std::nullopt;
  }
  return std::strtod(text.c_str(), nullptr);
}

bool plain_reads_as_string(const std::string& text) {
  return !is_yaml_null(text) && !parse_yaml_bool(text) && !parse_yaml_int(text) &&
         !parse_yaml_double(text);
}

std::string format_yaml_double(double value) {
  if (std::isnan(value)) {
    return ".nan";
  }
  if (std::isinf(value)) {
    return value > 0 ? ".inf" : "-.inf";
  }
  std::string text = sdk::ParamValue::format_double(value);
  // A dot in the mantissa, so YAML 1.1 readers (which need one) also read a float: 1.0e-06.
  if (text.find('.') == std::string::npos) {
    const size_t e = text.find_first_of("eE");
    text.insert(e == std::string::npos ? text.size() : e, ".0");
  }
  return text;
}

std::string format_yaml_string(const std::string& text, bool in_flow) {
  // Also quoted: what YAML 1.1 readers (PyYAML, older yaml-cpp uses) take for a bool.
  bool plain =
      plain_reads_as_string(text) &&
      !one_of(text, {"yes", "Yes", "YES", "no", "No", "NO", "on", "On", "ON", "off", "Off", "OFF"});
  if (plain) {
    // Indicators that cannot start a plain scalar, and sequences that end one early.
    const std::string first_bad = "-?:,[]{}#&*!|>'\"%@`";
    if (first_bad.find(text.front()) != std::string::npos) {
      plain = false;
    }
    if (text.front() == ' ' || text.back() == ' ') {
      plain = false;
    }
    if (text.find(": ") != std::string::npos || text.find(" #") != std::string::npos ||
        text.back() == ':') {
      plain = false;
    }
    if (in_flow && text.find_first_of(",[]{}") != std::string::npos) {
      plain = false;
    }
    for (unsigned char c : text) {
      if (c < 0x20 || c == 0x7f) {
        plain = false;
      }
    }
  }
  if (plain) {
    return text;
  }
  std::string quoted = "\"";
  for (unsigned char c : text) {
    switch (c) {
      case '"':
        quoted += "\\\"";
        break;
      case '\\':
        quoted += "\\\\";
        break;
      case '\n':
        quoted += "\\n";
        break;
      case '\t':
        quoted += "\\t";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\x%02x", c);
          quoted += buf;
        } else {
          quoted += static_cast<char>(c);
        }
    }
  }
  return quoted + "\"";
}

}  // namespace avm::config
