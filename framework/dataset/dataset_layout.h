// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The names of a dataset folder (format_version 1), as docs/dataset.md specifies them. The
// reader plugin (plugins/sources/dataset) cannot include this header (plugins see only the SDK)
// and repeats these strings; docs/dataset.md is the contract both follow, and the round-trip
// tests hold them together.
#ifndef AVM_FRAMEWORK_DATASET_DATASET_LAYOUT_H_
#define AVM_FRAMEWORK_DATASET_DATASET_LAYOUT_H_

namespace avm::dataset {

inline constexpr const char* kFormatName = "avm-slam-dataset";
inline constexpr int kFormatVersion = 1;

inline constexpr const char* kManifestFile = "dataset.yaml";  // written last
// Present while a writer is at work (or stopped before finishing): marks a half-written folder.
inline constexpr const char* kIncompleteMarker = "dataset.incomplete";
inline constexpr const char* kRigFile = "rig.yaml";
inline constexpr const char* kImuFile = "imu.csv";
inline constexpr const char* kWheelsFile = "wheels.csv";
inline constexpr const char* kCamerasFile = "cameras.csv";
inline constexpr const char* kBevFile = "bev.csv";
inline constexpr const char* kPreviewFile = "preview.png";
inline constexpr const char* kTrajectoryFile = "truth/trajectory.tum";
inline constexpr const char* kImagePosesFile = "truth/image_poses.tum";
inline constexpr const char* kTruthBevFile = "truth/bev.csv";

inline constexpr const char* kImuHeader = "stamp_ns,gyro_x,gyro_y,gyro_z,accel_x,accel_y,accel_z";
inline constexpr const char* kWheelsHeader =
    "stamp_ns,ticks_fl,ticks_fr,ticks_rl,ticks_rr,valid_mask";
inline constexpr const char* kStampHeader = "stamp_ns";  // bev.csv, truth/bev.csv

// Image folders: cameras/<camera>/, bev/, truth/labels/, truth/flare_free/, truth/flare_mask/;
// each image is <stamp_ns>.png, the stamp of its CSV row.
inline constexpr const char* kCamerasDir = "cameras";
inline constexpr const char* kBevDir = "bev";
inline constexpr const char* kLabelsDir = "truth/labels";
inline constexpr const char* kFlareFreeDir = "truth/flare_free";
inline constexpr const char* kFlareMaskDir = "truth/flare_mask";

}  // namespace avm::dataset

#endif  // AVM_FRAMEWORK_DATASET_DATASET_LAYOUT_H_
