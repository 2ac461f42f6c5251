// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Reading configuration files, from disk or from the copy of configs/ built into the binary.
//
// The built-in files are named "<built-in>/configs/default.yaml" and
// "<built-in>/configs/rigs/<name>.yaml". A relative path inside a built-in file resolves
// against its built-in folder, so the built-in default's `rig: {file: rigs/sim_garage.yaml}`
// names the built-in rig and `avm-slam run` works from any folder, installed or not.
#ifndef AVM_FRAMEWORK_CONFIG_SOURCE_FILE_H_
#define AVM_FRAMEWORK_CONFIG_SOURCE_FILE_H_

#include <string>
#include <vector>

namespace avm::config {

inline constexpr char kBuiltinPrefix[] = "<built-in>";
inline constexpr char kBuiltinDefaultConfig[] = "<built-in>/configs/default.yaml";

bool is_builtin_path(const std::string& path);
// Every built-in file, e.g. "<built-in>/configs/rigs/sim_garage.yaml", in name order.
std::vector<std::string> builtin_file_names();

bool source_file_exists(const std::string& path);
// The file's bytes; throws ConfigError "path: cannot read: <reason>".
std::string read_source_file(const std::string& path);

// The folder relative paths inside `file` resolve against: its absolute parent folder, or
// the built-in folder for a built-in file.
std::string directory_of(const std::string& file);
// `path` against `base_dir` (lexically normalized); absolute, built-in and empty paths are
// returned as they are (normalized).
std::string resolve_path(const std::string& path, const std::string& base_dir);

// A resolved path as a plugin can open it: a built-in file (e.g.
// <built-in>/configs/rigs/sim_garage.yaml, named by the built-in configuration) is copied once
// into a private temporary folder named by its content, since plugins open real files only;
// any other path is returned as it is.
std::string plugin_readable_path(const std::string& resolved);

}  // namespace avm::config

#endif  // AVM_FRAMEWORK_CONFIG_SOURCE_FILE_H_
