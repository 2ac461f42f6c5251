// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Figures of a flare remover on simulated frames against the simulator's truth, pooled over
// frames (header-only, for the specular plugin's tests):
//   mask IoU          predicted flare mask vs truth flare_mask, pixels whose truth label is 255
//                     (occluded, ego, unseen) excluded;
//   error in flares   mean |luminance − flare-free luminance| [grey] inside the truth mask,
//                     before (the flared BEV) and after removal;
//   paint change      mean |cleaned − flared| [grey] on the paint (truth labels 1..5) that no
//                     flare reaches (the flared and flare-free BEV are identical there), and
//                     the fraction of those pixels changed by more than 4 grey levels;
//   paint error       mean |cleaned − flare-free| [grey] on the paint that a flare reaches,
//                     before and after removal.
// Also: the flare-heavy selection (the frames whose truth flare fraction of seen pixels is in
// the top `fraction`).
#ifndef AVM_TESTS_PLUGINS_FLARE_SPECULAR_FLARE_EVALUATION_H_
#define AVM_TESTS_PLUGINS_FLARE_SPECULAR_FLARE_EVALUATION_H_

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "tests/support/sim_frames.h"

namespace avm::testing {

// Fraction of seen pixels (truth label != 255) in the truth flare mask.
inline double flare_fraction(const SimFrame& frame) {
  const cv::Mat seen = frame.labels != 255;
  const double n = cv::countNonZero(seen);
  return n > 0 ? cv::countNonZero(frame.flare_mask & seen) / n : 0.0;
}

// Indices of the frames whose flare fraction is in the top `fraction` (at least one).
inline std::vector<size_t> flare_heavy(const std::vector<SimFrame>& frames, double fraction) {
  std::vector<size_t> order(frames.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return flare_fraction(frames[a]) > flare_fraction(frames[b]);
  });
  const size_t keep = std::max<size_t>(1, static_cast<size_t>(std::ceil(frames.size() * fraction)));
  order.resize(std::min(keep, order.size()));
  std::sort(order.begin(), order.end());
  return order;
}

struct FlareScores {
  uint64_t mask_tp = 0, mask_fp = 0, mask_fn = 0;
  double error_before_sum = 0, error_after_sum = 0;
  uint64_t flare_pixels = 0;
  double paint_change_sum = 0;
  uint64_t paint_changed = 0, paint_pixels = 0;
  double paint_error_before_sum = 0, paint_error_after_sum = 0;
  uint64_t flared_paint_pixels = 0;

  double mask_iou() const {
    const double d = static_cast<double>(mask_tp + mask_fp + mask_fn);
    return d > 0 ? mask_tp / d : 0.0;
  }
  double error_before() const { return flare_pixels ? error_before_sum / flare_pixels : 0.0; }
  double error_after() const { return flare_pixels ? error_after_sum / flare_pixels : 0.0; }
  double error_reduction() const { return 1.0 - error_after() / error_before(); }
  double paint_change() const { return paint_pixels ? paint_change_sum / paint_pixels : 0.0; }
  double paint_error_before() const {
    return flared_paint_pixels ? paint_error_before_sum / flared_paint_pixels : 0.0;
  }
  double paint_error_after() const {
    return flared_paint_pixels ? paint_error_after_sum / flared_paint_pixels : 0.0;
  }
  double paint_changed_fraction() const {
    return paint_pixels ? static_cast<double>(paint_changed) / paint_pixels : 0.0;
  }

  // Adds one frame: `cleaned` (BGR8) and `mask` (GRAY8) from the remover.
  void add(const SimFrame& frame, const cv::Mat& cleaned, const cv::Mat& mask) {
    cv::Mat flared_y, free_y, clean_y;
    cv::cvtColor(frame.bev, flared_y, cv::COLOR_BGR2GRAY);
    cv::cvtColor(frame.flare_free, free_y, cv::COLOR_BGR2GRAY);
    cv::cvtColor(cleaned, clean_y, cv::COLOR_BGR2GRAY);
    cv::Mat flared;  // any specular light at all
    cv::absdiff(frame.bev, frame.flare_free, flared);
    cv::cvtColor(flared, flared, cv::COLOR_BGR2GRAY);
    for (int v = 0; v < frame.bev.rows; ++v) {
      const uint8_t* label = frame.labels.ptr<uint8_t>(v);
      const uint8_t* truth = frame.flare_mask.ptr<uint8_t>(v);
      const uint8_t* lit = flared.ptr<uint8_t>(v);
      const uint8_t* pred = mask.ptr<uint8_t>(v);
      const uint8_t* fy = flared_y.ptr<uint8_t>(v);
      const uint8_t* ty = free_y.ptr<uint8_t>(v);
      const uint8_t* cy = clean_y.ptr<uint8_t>(v);
      for (int u = 0; u < frame.bev.cols; ++u) {
        if (label[u] == 255) {
          continue;
        }
        const bool t = truth[u] != 0, p = pred[u] != 0;
        mask_tp += t && p ? 1 : 0;
        mask_fp += !t && p ? 1 : 0;
        mask_fn += t && !p ? 1 : 0;
        if (t) {
          error_before_sum += std::abs(fy[u] - ty[u]);
          error_after_sum += std::abs(cy[u] - ty[u]);
          ++flare_pixels;
        }
        if (label[u] >= 1 && label[u] <= 5 && lit[u] == 0) {
          const int change = std::abs(cy[u] - fy[u]);
          paint_change_sum += change;
          paint_changed += change > 4 ? 1 : 0;
          ++paint_pixels;
        } else if (label[u] >= 1 && label[u] <= 5) {
          paint_error_before_sum += std::abs(fy[u] - ty[u]);
          paint_error_after_sum += std::abs(cy[u] - ty[u]);
          ++flared_paint_pixels;
        }
      }
    }
  }
};

}  // namespace avm::testing

#endif  // AVM_TESTS_PLUGINS_FLARE_SPECULAR_FLARE_EVALUATION_H_
