// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// A dataset folder's dataset.yaml and rig.yaml (docs/dataset.md), read with yaml-cpp and
// checked before any event is streamed. Problems are sdk::Error naming the file, and the line
// and column where yaml-cpp knows them:
//   "<dir>/dataset.yaml: not an avm-slam dataset (format is 'x', expected 'avm-slam-dataset')"
//   "<dir>/dataset.yaml: format_version 2 is newer than this reader (1)"
//   "<dir>/rig.yaml: missing key 'bev'"
//   "<dir>/rig.yaml:12:5: cameras[1]: missing key 'width'"
//   "<dir>/dataset.yaml: cameras [front, left] differ from rig.yaml's [front, rear]"
// Thread-safety: reentrant.
#ifndef AVM_PLUGINS_SOURCES_DATASET_DATASET_MANIFEST_H_
#define AVM_PLUGINS_SOURCES_DATASET_DATASET_MANIFEST_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace avm::dataset_source {

inline constexpr int kFormatVersion = 1;

// The sensors in the kernel's fixed order, as dataset.yaml names them.
inline constexpr std::array<const char*, 6> kSensorNames = {"imu", "wheels",       "cameras",
                                                            "bev", "ground_truth", "truth_images"};

struct RigCamera {
  std::string name;
  int width = 0;   // [px]
  int height = 0;  // [px]
};

struct DatasetManifest {
  std::string name;
  std::vector<std::string> cameras;                       // rig order
  std::array<bool, 6> sensors{};                          // kSensorNames order
  std::array<int64_t, 6> counts{-1, -1, -1, -1, -1, -1};  // -1: not stated
  int64_t start_ns = -1;
  int64_t end_ns = -1;
  std::vector<std::string> truth_files;  // relative to truth/
  // From rig.yaml.
  std::string rig_yaml;  // verbatim
  std::vector<RigCamera> rig_cameras;
  int bev_width = 0;   // [px]
  int bev_height = 0;  // [px]
};

// Reads <dir>/dataset.yaml and <dir>/rig.yaml. Throws sdk::Error.
DatasetManifest read_manifest(const std::string& dir);

}  // namespace avm::dataset_source

#endif  // AVM_PLUGINS_SOURCES_DATASET_DATASET_MANIFEST_H_
