// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Shape features of the paint mask's connected components (8-connected), in metres on the
// floor, at the processing resolution. For component i (label i of `labels`, 1-based; entry 0
// is the background and unused):
//   area_m2          pixel count · mpp²
//   centre           centroid [m] in BEV axes (u right, v down, from the image's top-left)
//   angle            orientation of the principal axis [rad] in (−π/2, π/2], BEV axes
//   length_m/width_m extent along / across the principal axis (oriented bounding box)
//   stroke_m         mean stroke width 2 · area / perimeter (≈ width of a thin line)
//   max_width_m      diameter of the largest inscribed disc (2 · max distance transform)
//   fill             area / (length · width): 1 for a rectangle, low for combs and arrows
//   max_contrast     max over pixels of grey / floor − 1
//   edge_sharpness   mean |central-difference gradient| on boundary pixels / mean (grey − floor)
//                    inside, per metre: paint's step edges score high, soft flares low
// Buffers are members, reused. Not thread-safe.
#ifndef AVM_PLUGINS_SEGMENTERS_CLASSICAL_COMPONENT_FEATURES_H_
#define AVM_PLUGINS_SEGMENTERS_CLASSICAL_COMPONENT_FEATURES_H_

#include <opencv2/core.hpp>
#include <vector>

namespace avm::seg {

struct ComponentFeatures {
  int pixels = 0;
  double area_m2 = 0.0;
  cv::Point2d centre;  // [m]
  double angle = 0.0;  // [rad]
  double length_m = 0.0;
  double width_m = 0.0;
  double stroke_m = 0.0;
  double max_width_m = 0.0;
  double fill = 0.0;
  double max_contrast = 0.0;
  double edge_sharpness = 0.0;  // [1/m]
};

class ComponentMeasurer {
 public:
  // `mask`: CV_8UC1 paint mask (255 = paint); `grey`, `floor`: CV_8UC1 of the same size; `mpp`:
  // processing pixel size [m/px]. Fills labels() (CV_32S) and features() (index = label).
  void measure(const cv::Mat& mask, const cv::Mat& grey, const cv::Mat& floor, double mpp);

  const cv::Mat& labels() const { return labels_; }
  const std::vector<ComponentFeatures>& features() const { return features_; }

 private:
  // Per-component sums of one pass over the labels.
  struct Moments {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
    double contrast_sum = 0, boundary = 0, gradient_sum = 0;
    double max_ratio = 0, max_distance = 0;
    double lo_a = 0, hi_a = 0, lo_b = 0, hi_b = 0;  // oriented extents [px]
  };

  cv::Mat labels_, stats_, centroids_, distance_;
  std::vector<Moments> moments_;
  std::vector<ComponentFeatures> features_;
};

}  // namespace avm::seg

#endif  // AVM_PLUGINS_SEGMENTERS_CLASSICAL_COMPONENT_FEATURES_H_
