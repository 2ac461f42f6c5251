// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The preview strip of a dataset (preview.png): one frame's images side by side for a person
// to look at — the camera images (rig order), the BEV, the flare-free BEV and the labels in
// the palette below — each scaled to kPreviewHeight px (aspect kept) under a caption bar with
// its name. Missing images are left out. Deterministic: fixed interpolation, fixed font.
//
// Label palette (BGR), docs/dataset.md: 0 background (48, 48, 48) dark grey; 1 lane line
// (0, 215, 255) yellow; 2 parking-slot line (255, 255, 255) white; 3 zebra crossing
// (255, 160, 0) blue; 4 arrow (0, 200, 0) green; 5 other paint (200, 0, 200) magenta;
// 255 ignore (0, 0, 0) black; any other id (id·37, id·91, id·151) mod 256.
#ifndef AVM_FRAMEWORK_DATASET_PREVIEW_STRIP_H_
#define AVM_FRAMEWORK_DATASET_PREVIEW_STRIP_H_

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "avm/sdk/image.h"

namespace avm::dataset {

inline constexpr int kPreviewHeight = 320;  // [px] of each panel's image
inline constexpr int kPreviewCaption = 28;  // [px] caption bar above it

// One frame's images, copied from its events.
struct PreviewFrame {
  int64_t stamp_ns = 0;
  std::vector<std::string> camera_names;
  std::vector<sdk::Image> cameras;       // BGR8 or GRAY8, rig order
  std::optional<sdk::Image> bev;         // BGR8
  std::optional<sdk::Image> flare_free;  // BGR8
  std::optional<sdk::Image> labels;      // LABEL8

  bool empty() const { return cameras.empty() && !bev && !flare_free && !labels; }
};

// The BGR colour of a class id.
std::array<uint8_t, 3> label_colour(uint8_t id);

// The strip as a BGR8 image. Throws std::invalid_argument when `frame` is empty.
sdk::Image compose_preview(const PreviewFrame& frame);

}  // namespace avm::dataset

#endif  // AVM_FRAMEWORK_DATASET_PREVIEW_STRIP_H_
