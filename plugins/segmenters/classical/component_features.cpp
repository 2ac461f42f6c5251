// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/segmenters/classical/component_features.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace avm::seg {

void ComponentMeasurer::measure(const cv::Mat& mask, const cv::Mat& grey, const cv::Mat& floor,
                                double mpp) {
  const int count =
      cv::connectedComponentsWithStats(mask, labels_, stats_, centroids_, 8, CV_32S, cv::CCL_WU);
  cv::distanceTransform(mask, distance_, cv::DIST_L2, cv::DIST_MASK_3);
  moments_.assign(static_cast<size_t>(count), Moments{});
  const int rows = mask.rows, cols = mask.cols;

  // Pass 1: moments, contrast, boundary and its gradient, inscribed disc.
  for (int r = 0; r < rows; ++r) {
    const int* l = labels_.ptr<int>(r);
    const int* up = labels_.ptr<int>(std::max(r - 1, 0));
    const int* down = labels_.ptr<int>(std::min(r + 1, rows - 1));
    const uint8_t* g = grey.ptr<uint8_t>(r);
    const uint8_t* g_up = grey.ptr<uint8_t>(std::max(r - 1, 0));
    const uint8_t* g_down = grey.ptr<uint8_t>(std::min(r + 1, rows - 1));
    const uint8_t* f = floor.ptr<uint8_t>(r);
    const float* d = distance_.ptr<float>(r);
    for (int c = 0; c < cols; ++c) {
      const int id = l[c];
      if (id == 0) {
        continue;
      }
      Moments& m = moments_[static_cast<size_t>(id)];
      m.n += 1;
      m.sx += c;
      m.sy += r;
      m.sxx += static_cast<double>(c) * c;
      m.sxy += static_cast<double>(c) * r;
      m.syy += static_cast<double>(r) * r;
      const double floor_level = std::max<int>(f[c], 1);
      m.contrast_sum += g[c] - floor_level;
      m.max_ratio = std::max(m.max_ratio, g[c] / floor_level - 1.0);
      m.max_distance = std::max(m.max_distance, static_cast<double>(d[c]));
      const int cl = std::max(c - 1, 0), cr = std::min(c + 1, cols - 1);
      const bool boundary = r == 0 || r == rows - 1 || c == 0 || c == cols - 1 || l[cl] != id ||
                            l[cr] != id || up[c] != id || down[c] != id;
      if (boundary) {
        m.boundary += 1;
        m.gradient_sum += 0.5 * (std::abs(g[cr] - g[cl]) + std::abs(g_down[c] - g_up[c]));
      }
    }
  }

  features_.assign(static_cast<size_t>(count), ComponentFeatures{});
  std::vector<cv::Vec4d> axes(static_cast<size_t>(count));  // centre x, y, cos, sin
  for (int i = 1; i < count; ++i) {
    Moments& m = moments_[static_cast<size_t>(i)];
    const double mx = m.sx / m.n, my = m.sy / m.n;
    const double cxx = m.sxx / m.n - mx * mx, cxy = m.sxy / m.n - mx * my,
                 cyy = m.syy / m.n - my * my;
    const double angle = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);
    axes[static_cast<size_t>(i)] = {mx, my, std::cos(angle), std::sin(angle)};
    m.lo_a = m.lo_b = std::numeric_limits<double>::max();
    m.hi_a = m.hi_b = std::numeric_limits<double>::lowest();
    features_[static_cast<size_t>(i)].angle = angle;
  }
  // Pass 2: extents along and across the principal axis.
  for (int r = 0; r < rows; ++r) {
    const int* l = labels_.ptr<int>(r);
    for (int c = 0; c < cols; ++c) {
      const int id = l[c];
      if (id == 0) {
        continue;
      }
      const cv::Vec4d& ax = axes[static_cast<size_t>(id)];
      Moments& m = moments_[static_cast<size_t>(id)];
      const double dx = c - ax[0], dy = r - ax[1];
      const double a = dx * ax[2] + dy * ax[3], b = -dx * ax[3] + dy * ax[2];
      m.lo_a = std::min(m.lo_a, a);
      m.hi_a = std::max(m.hi_a, a);
      m.lo_b = std::min(m.lo_b, b);
      m.hi_b = std::max(m.hi_b, b);
    }
  }
  for (int i = 1; i < count; ++i) {
    const Moments& m = moments_[static_cast<size_t>(i)];
    ComponentFeatures& f = features_[static_cast<size_t>(i)];
    const cv::Vec4d& ax = axes[static_cast<size_t>(i)];
    f.pixels = static_cast<int>(m.n);
    f.area_m2 = m.n * mpp * mpp;
    f.centre = {ax[0] * mpp, ax[1] * mpp};
    const double length_px = m.hi_a - m.lo_a + 1.0, width_px = m.hi_b - m.lo_b + 1.0;
    f.length_m = length_px * mpp;
    f.width_m = width_px * mpp;
    f.stroke_m = 2.0 * m.n / std::max(m.boundary, 1.0) * mpp;
    f.max_width_m = 2.0 * m.max_distance * mpp;
    f.fill = m.n / (length_px * width_px);
    f.max_contrast = m.max_ratio;
    const double mean_contrast = std::max(m.contrast_sum / m.n, 1.0);
    f.edge_sharpness = m.gradient_sum / std::max(m.boundary, 1.0) / mean_contrast / mpp;
  }
}

}  // namespace avm::seg
