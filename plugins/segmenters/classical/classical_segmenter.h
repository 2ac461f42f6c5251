// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The classical BEV segmenter: paint mask by a local threshold against the floor level
// (paint_mask.h), connected components with shape features in metres (component_features.h),
// a class per component from rules on those features and on the neighbours
// (component_classifier.h); every pixel of a component takes its class.
//
// Input: a BGR8 BEV (CV_8UC3) at ClassicalOptions::metres_per_pixel; a pixel that is exactly
// (0, 0, 0) is unseen (outside every camera, the ego vehicle). Output: a LABEL8 image (CV_8UC1)
// of the input's size with the ids of ClassicalOptions::ids: background, the five marking
// classes, and `ignore` (255) on unseen pixels. Components are found at the processing
// resolution (`scale`); with full_resolution_boundaries the paint threshold is applied again at
// the input resolution, so the boundaries are the input's.
//
// Deterministic: the same image gives the same labels, whatever OpenCV's thread count.
// The returned image is a member, valid until the next segment() or destruction. Not
// thread-safe: one instance per thread.
#ifndef AVM_PLUGINS_SEGMENTERS_CLASSICAL_CLASSICAL_SEGMENTER_H_
#define AVM_PLUGINS_SEGMENTERS_CLASSICAL_CLASSICAL_SEGMENTER_H_

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "plugins/segmenters/classical/classical_options.h"
#include "plugins/segmenters/classical/component_classifier.h"
#include "plugins/segmenters/classical/component_features.h"
#include "plugins/segmenters/classical/paint_mask.h"

namespace avm::seg {

class ClassicalSegmenter {
 public:
  // Throws std::invalid_argument naming every bad option (validate_options).
  explicit ClassicalSegmenter(const ClassicalOptions& options);

  // Labels of `bgr` (CV_8UC3, non-empty); throws std::invalid_argument otherwise.
  const cv::Mat& segment(const cv::Mat& bgr);

  const ClassicalOptions& options() const { return options_; }
  // Of the last segment(), at the processing resolution: the paint mask, the component labels,
  // their features and classes (index = component label).
  const PaintMask& paint() const { return paint_; }
  const ComponentMeasurer& components() const { return measurer_; }
  const std::vector<uint8_t>& component_classes() const { return classes_; }

 private:
  ClassicalOptions options_;
  PaintMask paint_;
  ComponentMeasurer measurer_;
  ComponentClassifier classifier_;
  std::vector<uint8_t> classes_;
  cv::Mat class_small_, class_grown_, class_full_, floor_full_, labels_;
};

}  // namespace avm::seg

#endif  // AVM_PLUGINS_SEGMENTERS_CLASSICAL_CLASSICAL_SEGMENTER_H_
