// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// RunDirectory: where one run leaves everything it produced (DESIGN.md §5, docs/run-output.md).
//
// Files are written whole (to a temporary name, then renamed), so a reader never sees half a
// file. Content is deterministic: JSON objects are written with sorted keys and fixed
// formatting, and nothing but timing.json may hold wall-clock values.
//
// Opening a path that holds a previous run (it has manifest.json) replaces that run; a path
// that exists and holds anything else is refused, so a mistyped --run-dir never deletes a
// user's files.
#ifndef AVM_FRAMEWORK_IO_RUN_DIRECTORY_H_
#define AVM_FRAMEWORK_IO_RUN_DIRECTORY_H_

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "framework/io/stamped_pose.h"

namespace avm::io {

class RunDirectory {
 public:
  // Creates `path` (and its parents), replacing a previous run there. Throws
  // std::runtime_error naming the path when it holds something that is not a run directory
  // or cannot be created.
  static RunDirectory create(const std::filesystem::path& path);

  const std::filesystem::path& path() const { return path_; }

  // `relative` may contain folders (created as needed), e.g. "truth/trajectory.tum".
  void write_text(const std::string& relative, const std::string& content) const;
  // Sorted keys, two-space indentation, a final newline.
  void write_json(const std::string& relative, const nlohmann::json& value) const;
  void write_trajectory(const std::string& relative, const std::vector<StampedPose>& poses,
                        const std::vector<std::string>& header_comment) const;

 private:
  explicit RunDirectory(std::filesystem::path path) : path_(std::move(path)) {}
  std::filesystem::path path_;
};

// The marker that makes a folder a run directory.
inline constexpr const char* kRunManifestFile = "manifest.json";

}  // namespace avm::io

#endif  // AVM_FRAMEWORK_IO_RUN_DIRECTORY_H_
