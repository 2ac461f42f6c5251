// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// "did you mean ...?" for unknown keys, parameters and plugin names.
#ifndef AVM_FRAMEWORK_CONFIG_NEAREST_NAME_H_
#define AVM_FRAMEWORK_CONFIG_NEAREST_NAME_H_

#include <string>
#include <vector>

namespace avm::config {

// Levenshtein distance (insertions, deletions, substitutions; each costs 1).
size_t edit_distance(const std::string& a, const std::string& b);

// The candidate nearest to `given` when it is near enough to be a likely typo (distance at
// most 2, and less than half the name's length), else "". Ties go to the earlier candidate.
std::string nearest_name(const std::string& given, const std::vector<std::string>& candidates);

// "a, b, c", or "none" for an empty list.
std::string join_names(const std::vector<std::string>& names);

}  // namespace avm::config

#endif  // AVM_FRAMEWORK_CONFIG_NEAREST_NAME_H_
