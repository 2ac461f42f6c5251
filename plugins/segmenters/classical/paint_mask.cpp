// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/segmenters/classical/paint_mask.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace avm::seg {

int PaintMask::window_px() const {
  const int w = static_cast<int>(std::lround(options_.floor_window_m / processing_mpp()));
  return std::max(3, w | 1);
}

void PaintMask::compute(const cv::Mat& bgr) {
  CV_Assert(bgr.type() == CV_8UC3);
  grey_full_.create(bgr.size(), CV_8UC1);
  valid_full_.create(bgr.size(), CV_8UC1);
  for (int r = 0; r < bgr.rows; ++r) {
    const uint8_t* in = bgr.ptr<uint8_t>(r);
    uint8_t* g = grey_full_.ptr<uint8_t>(r);
    uint8_t* v = valid_full_.ptr<uint8_t>(r);
    for (int c = 0; c < bgr.cols; ++c, in += 3) {
      const uint8_t m = std::max(in[0], std::max(in[1], in[2]));
      g[c] = m;
      v[c] = (in[0] | in[1] | in[2]) != 0 ? 255 : 0;
    }
  }
  const cv::Size size(std::max(1, static_cast<int>(std::lround(bgr.cols * options_.scale))),
                      std::max(1, static_cast<int>(std::lround(bgr.rows * options_.scale))));
  if (size == bgr.size()) {
    grey_full_.copyTo(grey_);
    valid_full_.copyTo(valid_);
  } else {
    cv::resize(grey_full_, grey_, size, 0, 0, cv::INTER_AREA);
    cv::resize(valid_full_, work_, size, 0, 0, cv::INTER_AREA);
    cv::compare(work_, 255, valid_, cv::CMP_GE);  // every input pixel under it seen
  }

  // Fill unseen pixels with the mean of the seen ones within the window.
  const int k = window_px();
  grey_.copyTo(masked_);
  masked_.setTo(0, valid_ == 0);
  cv::boxFilter(masked_, sum_, CV_32F, cv::Size(k, k), cv::Point(-1, -1), false,
                cv::BORDER_REPLICATE);
  cv::boxFilter(valid_, count_, CV_32F, cv::Size(k, k), cv::Point(-1, -1), false,
                cv::BORDER_REPLICATE);
  filled_.create(size, CV_8UC1);
  for (int r = 0; r < size.height; ++r) {
    const uint8_t* g = grey_.ptr<uint8_t>(r);
    const uint8_t* v = valid_.ptr<uint8_t>(r);
    const float* s = sum_.ptr<float>(r);
    const float* n = count_.ptr<float>(r);
    uint8_t* f = filled_.ptr<uint8_t>(r);
    for (int c = 0; c < size.width; ++c) {
      if (v[c] != 0) {
        f[c] = g[c];
      } else {
        // count_ is in units of 255 per seen pixel.
        f[c] = n[c] > 0.0F ? cv::saturate_cast<uint8_t>(255.0F * s[c] / n[c]) : 0;
      }
    }
  }

  // Floor level: opening (removes everything narrower than the window), then box smoothing.
  cv::blur(filled_, work_, cv::Size(3, 3), cv::Point(-1, -1), cv::BORDER_REPLICATE);
  const cv::Mat square = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k));
  cv::morphologyEx(work_, filled_, cv::MORPH_OPEN, square, cv::Point(-1, -1), 1,
                   cv::BORDER_REPLICATE);
  cv::blur(filled_, floor_, cv::Size(k, k), cv::Point(-1, -1), cv::BORDER_REPLICATE);

  mask_.create(size, CV_8UC1);
  for (int r = 0; r < size.height; ++r) {
    const uint8_t* g = grey_.ptr<uint8_t>(r);
    const uint8_t* v = valid_.ptr<uint8_t>(r);
    const uint8_t* f = floor_.ptr<uint8_t>(r);
    uint8_t* m = mask_.ptr<uint8_t>(r);
    for (int c = 0; c < size.width; ++c) {
      m[c] = v[c] != 0 && is_paint(g[c], f[c]) ? 255 : 0;
    }
  }
  // Bright parts holding a square of blob_width_m (lit patches, flares, occluders' faces) are no
  // paint stroke; removing them also cuts the links they make between markings.
  const int b = static_cast<int>(std::lround(options_.blob_width_m / processing_mpp()));
  if (b >= 3) {
    const cv::Mat blob_square = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(b, b));
    cv::morphologyEx(mask_, work_, cv::MORPH_OPEN, blob_square);
    cv::dilate(work_, work_, cv::Mat());
    mask_.setTo(0, work_);
  }
}

}  // namespace avm::seg
