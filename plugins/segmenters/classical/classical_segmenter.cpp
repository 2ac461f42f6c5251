// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/segmenters/classical/classical_segmenter.h"

#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace avm::seg {
namespace {

const ClassicalOptions& checked(const ClassicalOptions& options) {
  check_options(options);
  return options;
}

}  // namespace

ClassicalSegmenter::ClassicalSegmenter(const ClassicalOptions& options)
    : options_(checked(options)), paint_(options), classifier_(options) {}

const cv::Mat& ClassicalSegmenter::segment(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    throw std::invalid_argument("classical segmenter: expected a non-empty BGR8 image, got " +
                                std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) + " of " +
                                std::to_string(bgr.channels()) + " channel(s)");
  }
  paint_.compute(bgr);
  measurer_.measure(paint_.mask(), paint_.grey(), paint_.floor(), paint_.processing_mpp());
  classifier_.classify(measurer_.features(), &classes_);

  const cv::Mat& components = measurer_.labels();
  class_small_.create(components.size(), CV_8UC1);
  for (int r = 0; r < components.rows; ++r) {
    const int* l = components.ptr<int>(r);
    uint8_t* out = class_small_.ptr<uint8_t>(r);
    for (int c = 0; c < components.cols; ++c) {
      out[c] = classes_[static_cast<size_t>(l[c])];
    }
  }

  const ClassIds& ids = options_.ids;
  const bool same_size = class_small_.size() == bgr.size();
  labels_.create(bgr.size(), CV_8UC1);
  if (same_size || !options_.full_resolution_boundaries) {
    if (same_size) {
      class_small_.copyTo(class_full_);
    } else {
      cv::resize(class_small_, class_full_, bgr.size(), 0, 0, cv::INTER_NEAREST);
    }
    for (int r = 0; r < bgr.rows; ++r) {
      const uint8_t* v = paint_.valid_full().ptr<uint8_t>(r);
      const uint8_t* k = class_full_.ptr<uint8_t>(r);
      uint8_t* out = labels_.ptr<uint8_t>(r);
      for (int c = 0; c < bgr.cols; ++c) {
        out[c] = v[c] != 0 ? k[c] : ids.ignore;
      }
    }
    return labels_;
  }

  // Full-resolution boundaries: the components' classes grown by one processing pixel, the
  // floor level interpolated, and each input pixel thresholded again.
  cv::dilate(class_small_, class_grown_, cv::Mat());
  cv::resize(class_grown_, class_full_, bgr.size(), 0, 0, cv::INTER_NEAREST);
  cv::resize(paint_.floor(), floor_full_, bgr.size(), 0, 0, cv::INTER_LINEAR);
  for (int r = 0; r < bgr.rows; ++r) {
    const uint8_t* v = paint_.valid_full().ptr<uint8_t>(r);
    const uint8_t* g = paint_.grey_full().ptr<uint8_t>(r);
    const uint8_t* f = floor_full_.ptr<uint8_t>(r);
    const uint8_t* k = class_full_.ptr<uint8_t>(r);
    uint8_t* out = labels_.ptr<uint8_t>(r);
    for (int c = 0; c < bgr.cols; ++c) {
      if (v[c] == 0) {
        out[c] = ids.ignore;
      } else {
        out[c] =
            k[c] != ids.background && paint_.is_paint_boundary(g[c], f[c]) ? k[c] : ids.background;
      }
    }
  }
  return labels_;
}

}  // namespace avm::seg
