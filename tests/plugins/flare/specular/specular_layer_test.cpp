// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// SpecularLayerRemover on a synthetic BEV whose diffuse image, specular layer and flare mask are
// known exactly: a noisy grey floor, white paint (thin lines and a 0.45 m zebra-like stripe, one
// line crossing the streak), and one soft streak added in linear radiance (gamma 2) with the
// paint reflecting 0.35 of the floor's specular light, as the garage simulator renders it.
#include "plugins/flare/specular/specular_layer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace {

using avm::flare::SpecularGeometry;
using avm::flare::SpecularLayerRemover;
using avm::flare::SpecularOptions;

constexpr int kSize = 400;
constexpr double kMpp = 0.02;  // [m/px]

struct Synthetic {
  cv::Mat flared, flare_free, truth_mask, paint;
};

uint8_t encode(double lin) {
  return static_cast<uint8_t>(std::lround(255.0 * std::sqrt(std::min(1.0, std::max(0.0, lin)))));
}

// A deterministic noise value in [-1, 1] for pixel (u, v).
double noise(int u, int v) {
  uint64_t x = static_cast<uint64_t>(u) * 0x9E3779B97F4A7C15ULL ^ static_cast<uint64_t>(v + 7);
  x ^= x >> 31;
  x *= 0xBF58476D1CE4E5B9ULL;
  x ^= x >> 29;
  return static_cast<double>(x % 2001) / 1000.0 - 1.0;
}

Synthetic make_synthetic() {
  Synthetic s;
  s.flared.create(kSize, kSize, CV_8UC3);
  s.flare_free.create(kSize, kSize, CV_8UC3);
  s.truth_mask.create(kSize, kSize, CV_8U);
  s.paint.create(kSize, kSize, CV_8U);
  const double floor = std::pow(100.0 / 255.0, 2.0);
  for (int v = 0; v < kSize; ++v) {
    for (int u = 0; u < kSize; ++u) {
      // Paint: a slot line across the streak (v 140-146), a line away from it (u 60-66) and a
      // 0.45 m stripe (u 300-322, v 40-200).
      const bool paint = (u >= 60 && u < 67) || (v >= 140 && v < 147 && u < 250) ||
                         (u >= 300 && u < 323 && v >= 40 && v < 200);
      // The streak: along v through u = 120, 0.6 m wide (σ 0.15 m), 2.4 m long, peak 2 x floor.
      const double du = (u - 120) * kMpp / 0.15, dv = (v - 150) * kMpp / 0.8;
      const double specular = 2.0 * floor * std::exp(-0.5 * (du * du + dv * dv * dv * dv));
      const double diffuse = (paint ? 1.56 : 1.0) * floor * (1.0 + 0.03 * noise(u, v));
      const double gloss = paint ? 0.35 : 1.0;
      const uint8_t f = encode(diffuse), b = encode(diffuse + gloss * specular);
      s.flare_free.at<cv::Vec3b>(v, u) = cv::Vec3b(f, f, f);
      s.flared.at<cv::Vec3b>(v, u) = cv::Vec3b(b, b, b);
      s.truth_mask.at<uint8_t>(v, u) = gloss * specular > 0.2 * diffuse ? 255 : 0;
      s.paint.at<uint8_t>(v, u) = paint ? 255 : 0;
    }
  }
  return s;
}

SpecularGeometry geometry() {
  SpecularGeometry g;
  g.width_px = kSize;
  g.height_px = kSize;
  g.metres_per_pixel = kMpp;
  g.cameras_px = {{120.0, 0.0}};
  return g;
}

double mean_abs_diff(const cv::Mat& a, const cv::Mat& b, const cv::Mat& where) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  return cv::mean(d, where)[0];
}

TEST(SpecularLayerRemover, SubtractsPartOfTheStreakAndKeepsPaint) {
  const Synthetic s = make_synthetic();
  SpecularLayerRemover remover(SpecularOptions{}, geometry());
  remover.remove(s.flared);
  const cv::Mat& mask = remover.mask();
  const double tp = cv::countNonZero(mask & s.truth_mask);
  const double iou = tp / cv::countNonZero(mask | s.truth_mask);
  const double before = mean_abs_diff(s.flared, s.flare_free, s.truth_mask);
  const double after = mean_abs_diff(remover.cleaned(), s.flare_free, s.truth_mask);
  cv::Mat far_paint = s.paint.clone();
  far_paint.setTo(0, s.truth_mask);
  cv::Mat far_from_streak = cv::Mat::zeros(kSize, kSize, CV_8U);
  far_from_streak.colRange(200, kSize).setTo(255);
  const double paint_change =
      mean_abs_diff(remover.cleaned(), s.flared, far_paint & far_from_streak);
  std::printf("synthetic: mask IoU %.3f, error in flare %.2f -> %.2f grey, paint change %.3f\n",
              iou, before, after, paint_change);
  // Measured when this test landed (default options): IoU 0.505, error 35.9 -> 23.7 grey (34 %
  // less), the distant 0.45 m stripe changed by 3.76 grey on average. The paint_width_m opening
  // clips the top ~40 % of a 0.6 m wide streak's core, hence the modest removal; bounds per the
  // project's rules (build/h2/tests/specular_layer_test).
  EXPECT_GT(iou, 0.40);
  EXPECT_LT(after, 0.79 * before);
  // H4's revision (paint-fraction subtraction, push-pull fill; build/h4/tests/specular_layer_test):
  // IoU 0.467, error 35.9 -> 20.4 grey (43 % less), distant stripe changed by 6.01 grey: its
  // contrast here (1.56) is below wide_paint_ratio (1.8; simulator paint is ~2.7x the floor), so
  // it is not recognised as wide paint. Bound 1.4 x 6.01.
  // H5's revision (median background, opening floor, full subtraction; build/h5/tests/
  // specular_layer_test): IoU 0.651, error 35.9 -> 26.1 grey (27 % less), distant stripe changed
  // by 0.000 grey. The error bound above (0.79 x) still holds; the others are looser than H5's.
  // Flare's revision (radial background, angular floor; build/flare/tests/specular_layer_test):
  // IoU 0.628, error 35.94 -> 25.79 grey (28 % less), distant stripe changed by 0.000 grey. IoU
  // bound 0.628 - 20 % of (1 - 0.628); the error bound (0.79 x) is tighter than 1.25 x 25.79.
  EXPECT_GT(iou, 0.55);
  EXPECT_LT(paint_change, 8.4);
}

// The radial cue: the streak runs along the camera's ray (camera at (120, 0)) and the slot line
// crosses it. Opened along the rays, the background passes over the line's crossing, where a
// square median of paint-replaced grey sees the line; the floor is opened across the azimuth.
// Against the square estimate (radial_window_m = 0, angular_window_deg = 0): the error on the
// lit paint and on the whole streak, printed; bounded as measured below.
TEST(SpecularLayerRemover, RadialCueOnARadialStreak) {
  const Synthetic s = make_synthetic();
  SpecularOptions square;
  square.radial_window_m = 0.0;
  square.angular_window_deg = 0.0;
  SpecularLayerRemover radial_remover(SpecularOptions{}, geometry());
  SpecularLayerRemover square_remover(square, geometry());
  radial_remover.remove(s.flared);
  square_remover.remove(s.flared);
  const cv::Mat lit_paint = s.paint & s.truth_mask;
  const double before = mean_abs_diff(s.flared, s.flare_free, s.truth_mask);
  const double radial = mean_abs_diff(radial_remover.cleaned(), s.flare_free, s.truth_mask);
  const double plain = mean_abs_diff(square_remover.cleaned(), s.flare_free, s.truth_mask);
  const double paint_before = mean_abs_diff(s.flared, s.flare_free, lit_paint);
  const double paint_radial = mean_abs_diff(radial_remover.cleaned(), s.flare_free, lit_paint);
  const double paint_plain = mean_abs_diff(square_remover.cleaned(), s.flare_free, lit_paint);
  std::printf(
      "error in flare %.2f grey: radial %.2f, square %.2f; on lit paint %.2f: radial "
      "%.2f, square %.2f\n",
      before, radial, plain, paint_before, paint_radial, paint_plain);
  // Measured when this test landed (build/flare/tests/specular_layer_test): streak 35.94 ->
  // radial 25.79, square 24.74 grey (the square opening clips less of this lone streak); lit
  // paint 20.38 -> radial 8.73, square 9.37 grey. Bounds: radial below square on the lit paint,
  // and 1.25 x the measured radial figures.
  EXPECT_LT(paint_radial, paint_plain);
  EXPECT_LT(paint_radial, 1.25 * 8.73);
  EXPECT_LT(radial, 1.25 * 25.79);
  // Without cameras the remover falls back to the square estimate, byte for byte.
  SpecularGeometry no_cameras = geometry();
  no_cameras.cameras_px.clear();
  SpecularLayerRemover fallback(SpecularOptions{}, no_cameras);
  fallback.remove(s.flared);
  EXPECT_EQ(cv::norm(fallback.cleaned(), square_remover.cleaned(), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(fallback.mask(), square_remover.mask(), cv::NORM_INF), 0.0);
}

TEST(SpecularLayerRemover, RerunIsIdentical) {
  const Synthetic s = make_synthetic();
  SpecularLayerRemover a(SpecularOptions{}, geometry());
  SpecularLayerRemover b(SpecularOptions{}, geometry());
  a.remove(s.flared);
  b.remove(s.flare_free);
  b.remove(s.flared);  // state from an earlier frame must not leak into this one
  EXPECT_EQ(cv::norm(a.cleaned(), b.cleaned(), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.mask(), b.mask(), cv::NORM_INF), 0.0);
}

TEST(SpecularLayerRemover, RejectsWrongInput) {
  SpecularLayerRemover remover(SpecularOptions{}, geometry());
  try {
    remover.remove(cv::Mat(kSize, kSize + 1, CV_8UC3, cv::Scalar::all(100)));
    FAIL() << "a BEV of the wrong size was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("expected a BGR8 BEV of 400x400"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("got 401x400"), std::string::npos) << e.what();
  }
  EXPECT_THROW(remover.remove(cv::Mat(kSize, kSize, CV_8UC1, cv::Scalar::all(100))),
               std::invalid_argument);
}

TEST(SpecularLayerRemover, ValidationNamesEveryBadOption) {
  SpecularOptions o;
  o.gamma = 0.5;
  o.seed_ratio = 0.01;
  o.paint_gloss = 2.0;
  o.angular_window_deg = 180.0;
  o.radial_window_m = -1.0;
  try {
    SpecularLayerRemover remover(o, geometry());
    FAIL() << "bad options were accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gamma"), std::string::npos) << what;
    EXPECT_NE(what.find("seed_ratio"), std::string::npos) << what;
    EXPECT_NE(what.find("paint_gloss"), std::string::npos) << what;
    EXPECT_NE(what.find("angular_window_deg"), std::string::npos) << what;
    EXPECT_NE(what.find("radial_window_m"), std::string::npos) << what;
  }
  EXPECT_TRUE(avm::flare::validate(SpecularOptions{}).empty());
}

}  // namespace
