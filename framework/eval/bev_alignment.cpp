// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/bev_alignment.h"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace avm::eval {
namespace {

// Sub-pixel offset of a peak from its two neighbours' scores.
double parabola_offset(float left, float centre, float right) {
  const double d = left - 2.0 * centre + right;
  return d < 0.0 ? std::clamp(0.5 * (left - right) / d, -0.5, 0.5) : 0.0;
}

// stitched, reference: BGR8 BEV images of `bev`'s size; valid masks GRAY8 (255 = data).
}  // namespace

TileAlignment align_tiles(const cv::Mat& stitched, const cv::Mat& stitched_valid,
                          const cv::Mat& reference, const cv::Mat& reference_valid,
                          const sdk::BevGeometry& bev, const TileAlignmentOptions& o) {
  if (stitched.size() != reference.size() || stitched_valid.size() != stitched.size() ||
      reference_valid.size() != reference.size()) {
    throw std::invalid_argument("tile alignment: the images differ in size");
  }
  cv::Mat grey_s, grey_r;
  cv::cvtColor(stitched, grey_s, cv::COLOR_BGR2GRAY);
  cv::cvtColor(reference, grey_r, cv::COLOR_BGR2GRAY);
  cv::Mat both = stitched_valid & reference_valid;
  cv::Mat gx, gy;
  cv::Sobel(grey_r, gx, CV_32F, 1, 0, 3, 1.0 / 8.0);
  cv::Sobel(grey_r, gy, CV_32F, 0, 1, 3, 1.0 / 8.0);
  const cv::Mat gxx = gx.mul(gx), gyy = gy.mul(gy), gxy = gx.mul(gy);
  TileAlignment out;
  const int t = o.tile_px;
  const int m = o.max_shift_px;
  for (int v0 = m; v0 + t + m <= grey_r.rows; v0 += t) {
    for (int u0 = m; u0 + t + m <= grey_r.cols; u0 += t) {
      const auto xy = bev.base_from_pixel(u0 + 0.5 * (t - 1), v0 + 0.5 * (t - 1));
      if (std::hypot(xy[0], xy[1]) > o.radius_m) {
        continue;
      }
      const cv::Rect tile(u0, v0, t, t);
      if (cv::countNonZero(both(tile)) < o.min_valid * t * t) {
        continue;
      }
      cv::Scalar mean, stddev;
      cv::meanStdDev(grey_r(tile), mean, stddev);
      const double sxx = cv::mean(gxx(tile))[0], syy = cv::mean(gyy(tile))[0];
      const double sxy = cv::mean(gxy(tile))[0];
      const double lambda_min =
          0.5 * (sxx + syy) - std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
      if (stddev[0] < o.min_stddev || lambda_min < o.min_gradient_eigenvalue) {
        continue;
      }
      cv::Mat score;
      cv::matchTemplate(grey_s(cv::Rect(u0 - m, v0 - m, t + 2 * m, t + 2 * m)), grey_r(tile), score,
                        cv::TM_CCOEFF_NORMED);
      cv::Point peak;
      cv::minMaxLoc(score, nullptr, nullptr, nullptr, &peak);
      double dx = peak.x - m;
      double dy = peak.y - m;
      if (peak.x > 0 && peak.x < score.cols - 1) {
        dx += parabola_offset(score.at<float>(peak.y, peak.x - 1), score.at<float>(peak),
                              score.at<float>(peak.y, peak.x + 1));
      }
      if (peak.y > 0 && peak.y < score.rows - 1) {
        dy += parabola_offset(score.at<float>(peak.y - 1, peak.x), score.at<float>(peak),
                              score.at<float>(peak.y + 1, peak.x));
      }
      out.shifts_px.push_back(std::hypot(dx, dy));
    }
  }
  return out;
}

// Pixels of a BGR8 image that carry data (any channel nonzero), GRAY8 255.
cv::Mat nonblack(const cv::Mat& bgr) {
  cv::Mat planes[3];
  cv::split(bgr, planes);
  return (planes[0] | planes[1] | planes[2]) > 0;
}

}  // namespace avm::eval
