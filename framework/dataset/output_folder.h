// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// What an output folder holds before a dataset is written into it, so that a mistyped --out
// never deletes a user's files: only an empty folder, a missing one, or a previous dataset
// (complete: dataset.yaml of format avm-slam-dataset; or half-written: the dataset.incomplete
// marker) may be written into, and a previous dataset only when replacing is asked for.
#ifndef AVM_FRAMEWORK_DATASET_OUTPUT_FOLDER_H_
#define AVM_FRAMEWORK_DATASET_OUTPUT_FOLDER_H_

#include <filesystem>
#include <string>

namespace avm::dataset {

enum class FolderState {
  kMissing,            // does not exist (it is created)
  kEmpty,              // an empty folder
  kDataset,            // a previous, complete dataset
  kIncompleteDataset,  // a dataset whose writer did not finish
  kOther               // a file, or a folder holding anything else
};

struct FolderInspection {
  FolderState state = FolderState::kMissing;
  std::string description;  // e.g. "a previous dataset 'garage_a' (format_version 1)"
};

FolderInspection inspect_output_folder(const std::filesystem::path& path);

// Makes `path` an empty folder: creates it, or empties a previous dataset when `replace` is
// set. Throws std::runtime_error naming the path and what it holds otherwise.
void prepare_output_folder(const std::filesystem::path& path, bool replace);

}  // namespace avm::dataset

#endif  // AVM_FRAMEWORK_DATASET_OUTPUT_FOLDER_H_
