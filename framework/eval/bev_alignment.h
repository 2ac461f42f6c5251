// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The stitcher's alignment metric (issue 6, docs/results.md): a stitched BEV against a reference
// BEV of the same geometry (the simulator's). The BEV is cut into 64 x 64 px tiles; a tile counts
// when its centre lies within `radius_m` of base_link, it is textured (the reference tile's grey
// std-dev >= min_stddev, and its gradients span both directions: the structure tensor's smaller
// eigenvalue >= min_gradient_eigenvalue) and both images hold data in >= min_valid of its
// pixels. For each, the shift (dx, dy) within +-max_shift px that maximizes the normalized
// cross-correlation (cv::TM_CCOEFF_NORMED) of the reference tile against the stitched BEV is
// found, refined to sub-pixel by a parabola through the peak's neighbours; |shift| is reported.
#ifndef AVM_FRAMEWORK_EVAL_BEV_ALIGNMENT_H_
#define AVM_FRAMEWORK_EVAL_BEV_ALIGNMENT_H_

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "avm/sdk/rig.h"

namespace avm::eval {

struct TileAlignmentOptions {
  int tile_px = 64;
  int max_shift_px = 8;
  double radius_m = 5.0;    // [m] tile centre to base_link
  double min_stddev = 6.0;  // [grey levels] reference tile texture
  // [grey levels^2 / px^2] the smaller eigenvalue of the reference tile's mean gradient structure
  // tensor (Sobel / 8): texture in both directions, so that the shift is defined (a lone
  // straight line does not count, nor noise alone: sigma 3 gives about 1.7).
  double min_gradient_eigenvalue = 2.0;
  double min_valid = 0.9;  // fraction of tile pixels with data in both images
};

struct TileAlignment {
  std::vector<double> shifts_px;  // |shift| per counted tile
  int tiles() const { return static_cast<int>(shifts_px.size()); }
  int within(double px) const {
    return static_cast<int>(
        std::count_if(shifts_px.begin(), shifts_px.end(), [px](double s) { return s <= px; }));
  }
  double fraction_within(double px) const {
    return shifts_px.empty() ? 0.0 : static_cast<double>(within(px)) / tiles();
  }
  double quantile(double q) const {
    if (shifts_px.empty()) {
      return 0.0;
    }
    std::vector<double> s = shifts_px;
    std::sort(s.begin(), s.end());
    const double rank = q * static_cast<double>(s.size() - 1);
    return s[std::min(s.size() - 1, static_cast<size_t>(std::lround(rank)))];
  }
  void append(const TileAlignment& other) {
    shifts_px.insert(shifts_px.end(), other.shifts_px.begin(), other.shifts_px.end());
  }
  // One machine-readable line for the results script.
  std::string result_line(const std::string& name) const {
    char line[256];
    std::snprintf(line, sizeof line,
                  "RESULT %s tiles=%d within_2px=%d fraction_within_2px=%.4f median_px=%.3f "
                  "p95_px=%.3f",
                  name.c_str(), tiles(), within(2.0), fraction_within(2.0), quantile(0.5),
                  quantile(0.95));
    return line;
  }
};

// stitched, reference: BGR8 BEV images of `bev`'s size; valid masks GRAY8 (255 = data).
// Throws std::invalid_argument when the sizes differ.
TileAlignment align_tiles(const cv::Mat& stitched, const cv::Mat& stitched_valid,
                          const cv::Mat& reference, const cv::Mat& reference_valid,
                          const sdk::BevGeometry& bev, const TileAlignmentOptions& options = {});

// Pixels of a BGR8 image that carry data (any channel nonzero), GRAY8 255.
cv::Mat nonblack(const cv::Mat& bgr);

}  // namespace avm::eval

#endif  // AVM_FRAMEWORK_EVAL_BEV_ALIGNMENT_H_
