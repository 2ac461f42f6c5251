// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Paint mask of a BEV image: paint is brighter than the local floor. At the processing
// resolution (ClassicalOptions::scale of the input):
//   grey   max(B, G, R) (yellow paint stays bright), area-averaged from the input;
//   valid  255 where every input pixel under it is seen (an unseen BEV pixel is exactly 0, 0, 0);
//   floor  the grey opening of the (valid-filled, 3 × 3 smoothed) grey image with a square of
//          floor_window_m, box-smoothed: the floor level under strokes narrower than the window,
//          robust to exposure seams, vignetting and stains wider than it;
//   mask   255 where valid, grey ≥ floor · (1 + threshold_ratio) and grey ≥ floor +
//          threshold_offset.
// Invalid input pixels are filled with the mean of the valid ones within the window first, so
// the black border neither darkens nor brightens the floor level beside it.
// Buffers are members, reused from frame to frame. Not thread-safe: one per segmenter.
#ifndef AVM_PLUGINS_SEGMENTERS_CLASSICAL_PAINT_MASK_H_
#define AVM_PLUGINS_SEGMENTERS_CLASSICAL_PAINT_MASK_H_

#include <opencv2/core.hpp>

#include "plugins/segmenters/classical/classical_options.h"

namespace avm::seg {

class PaintMask {
 public:
  explicit PaintMask(const ClassicalOptions& options) : options_(options) {}

  // `bgr`: CV_8UC3 BEV at the input scale. Fills the images below; also the full-resolution
  // grey and validity (grey_full(), valid_full()).
  void compute(const cv::Mat& bgr);

  // Processing-resolution images (CV_8UC1), valid until the next compute().
  const cv::Mat& grey() const { return grey_; }
  const cv::Mat& valid() const { return valid_; }
  const cv::Mat& floor() const { return floor_; }
  const cv::Mat& mask() const { return mask_; }
  // Input-resolution max(B, G, R) and validity (255 = seen).
  const cv::Mat& grey_full() const { return grey_full_; }
  const cv::Mat& valid_full() const { return valid_full_; }
  // The weaker test of input-resolution pixels next to a component: boundary_ratio and half the
  // offset.
  bool is_paint_boundary(int grey, int floor) const {
    return grey >= floor + 0.5 * options_.threshold_offset &&
           grey >= floor * (1.0 + options_.boundary_ratio);
  }
  // Processing pixel size [m/px].
  double processing_mpp() const { return options_.metres_per_pixel / options_.scale; }
  // Floor window at the processing resolution [px], odd, ≥ 3.
  int window_px() const;

  // True when a pixel of grey value `grey` over floor level `floor` passes the paint threshold.
  bool is_paint(int grey, int floor) const {
    return grey >= floor + options_.threshold_offset &&
           grey >= floor * (1.0 + options_.threshold_ratio);
  }

 private:
  ClassicalOptions options_;
  cv::Mat grey_full_, valid_full_;
  cv::Mat grey_, valid_, floor_, mask_;
  cv::Mat masked_, sum_, count_, filled_, work_;
};

}  // namespace avm::seg

#endif  // AVM_PLUGINS_SEGMENTERS_CLASSICAL_PAINT_MASK_H_
