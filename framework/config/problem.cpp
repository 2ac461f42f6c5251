// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/problem.h"

#include <algorithm>
#include <tuple>
#include <utility>

namespace avm::config {
namespace {

std::string join_lines(const std::vector<Problem>& problems) {
  std::string text;
  for (const auto& p : problems) {
    text += (text.empty() ? "" : "\n") + p.to_string();
  }
  return text;
}

}  // namespace

std::string Location::to_string() const {
  if (from_override()) {
    return override_text;
  }
  if (file.empty()) {
    return "";
  }
  if (line <= 0) {
    return file;
  }
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string Problem::to_string() const {
  std::string text = where.to_string();
  const bool own_key = where.from_override() && key_path == where.override_key;
  if (!key_path.empty() && !own_key) {
    text += (text.empty() ? "" : ": ") + key_path;
  }
  return text + (text.empty() ? "" : ": ") + message;
}

void sort_problems(std::vector<Problem>* problems) {
  std::stable_sort(problems->begin(), problems->end(), [](const Problem& a, const Problem& b) {
    // File positions first (by file, line, column); overrides after, in the order given.
    const auto key = [](const Problem& p) {
      const bool ov = p.where.from_override();
      return std::make_tuple(ov, ov ? std::string() : p.where.file, ov ? 0 : p.where.line,
                             ov ? 0 : p.where.column, ov ? p.where.override_order : 0);
    };
    return key(a) < key(b);
  });
}

ConfigError::ConfigError(std::vector<Problem> problems)
    : std::runtime_error(join_lines(problems)), problems_(std::move(problems)) {}

}  // namespace avm::config
