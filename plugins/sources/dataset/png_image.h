// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Reading one of a dataset's PNG images with the checks that keep a bad file from reaching the
// decoder or the pipeline, each an sdk::Error naming the file:
//   "<file>: missing (listed at <csv>:<line>)"
//   "<file>: not a PNG image (bad magic number)"      the first 8 bytes are not the signature
//   "<file>: truncated or corrupt PNG"                no IEND chunk at the end, or decode fails
//   "<file>: 16-bit PNG; dataset images are 8-bit"
//   "<file>: 4 channels; <what> images are BGR8 (3 channels)"  (or "1 channel; ...")
//   "<file>: 640x480 px; the rig says 1280x960 for <what>"
// Thread-safety: reentrant (the buffer is the caller's).
#ifndef AVM_PLUGINS_SOURCES_DATASET_PNG_IMAGE_H_
#define AVM_PLUGINS_SOURCES_DATASET_PNG_IMAGE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "avm/sdk/image.h"

namespace avm::dataset_source {

struct ImageExpectation {
  std::string what;  // "camera front", "bev", "truth labels", for messages
  int width = 0;     // [px]
  int height = 0;    // [px]
  bool allow_bgr = true;
  bool allow_gray = false;
  avm_pixel_format gray_format = AVM_PIXEL_GRAY8;  // a 1-channel PNG becomes this
};

// Reads and checks `path` into *image (stamp left as is). `listed_at` ("<csv>:<line>") names
// the row that lists it. `buffer` holds the file's bytes (reused).
void read_png(const std::string& path, const std::string& listed_at, const ImageExpectation& expect,
              std::vector<uint8_t>* buffer, sdk::Image* image);

}  // namespace avm::dataset_source

#endif  // AVM_PLUGINS_SOURCES_DATASET_PNG_IMAGE_H_
