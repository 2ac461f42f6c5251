// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/dataset/output_folder.h"

#include <fstream>
#include <stdexcept>
#include <system_error>

#include "framework/dataset/dataset_layout.h"

namespace avm::dataset {
namespace {

namespace fs = std::filesystem;

// The value of a top-level `key: value` line of dataset.yaml ("" when absent). The writer's
// own lines are plain, so no YAML parser is needed to recognise them.
std::string manifest_value(const fs::path& manifest, const std::string& key) {
  std::ifstream in(manifest);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + ": ", 0) == 0) {
      std::string value = line.substr(key.size() + 2);
      if (value.size() >= 2 && value.front() == '"' && value.back() == '"') {
        value = value.substr(1, value.size() - 2);
      }
      return value;
    }
  }
  return "";
}

}  // namespace

FolderInspection inspect_output_folder(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    return {FolderState::kMissing, "a new folder"};
  }
  if (!fs::is_directory(path, ec)) {
    return {FolderState::kOther, "a file, not a folder"};
  }
  if (fs::is_empty(path, ec)) {
    return {FolderState::kEmpty, "an empty folder"};
  }
  const fs::path manifest = path / kManifestFile;
  if (fs::exists(path / kIncompleteMarker, ec)) {
    return {FolderState::kIncompleteDataset,
            std::string("a half-written dataset (") + kIncompleteMarker + " present)"};
  }
  if (fs::is_regular_file(manifest, ec) && manifest_value(manifest, "format") == kFormatName) {
    return {FolderState::kDataset, "a previous dataset '" + manifest_value(manifest, "name") +
                                       "' (format_version " +
                                       manifest_value(manifest, "format_version") + ")"};
  }
  return {FolderState::kOther, "files that are not an avm-slam dataset"};
}

void prepare_output_folder(const fs::path& path, bool replace) {
  const FolderInspection found = inspect_output_folder(path);
  switch (found.state) {
    case FolderState::kMissing:
    case FolderState::kEmpty:
      break;
    case FolderState::kDataset:
    case FolderState::kIncompleteDataset:
      if (!replace) {
        throw std::runtime_error(path.string() + " holds " + found.description +
                                 "; it is replaced only when asked to (--force)");
      }
      for (const auto& entry : fs::directory_iterator(path)) {
        fs::remove_all(entry.path());
      }
      break;
    case FolderState::kOther:
      throw std::runtime_error("refusing to write a dataset into " + path.string() + ": it holds " +
                               found.description + " (choose an empty or new folder)");
  }
  fs::create_directories(path);
}

}  // namespace avm::dataset
