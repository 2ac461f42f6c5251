// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The classical segmenter's core on synthetic BEVs: each kind of marking drawn with the
// simulator's dimensions (plugins/sources/garage_sim/sim/aisle_markings.cpp, arrow_shapes.cpp,
// text_glyphs.cpp) on a grey, noisy, vignetted floor gets its class; unseen pixels get 255;
// bad options and inputs are refused naming the key; the output is deterministic.
#include "plugins/segmenters/classical/classical_segmenter.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

namespace {

using avm::seg::ClassicalOptions;
using avm::seg::ClassicalSegmenter;
using ::testing::HasSubstr;

constexpr double kMpp = 0.021;  // [m/px], the tests' BEV
constexpr int kWidth = 677, kHeight = 816;

using Polygon = std::vector<cv::Point2d>;  // [m], BEV axes from the top-left corner

Polygon rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// A floor of grey 110 with a left-to-right exposure ramp (±15 %), Gaussian noise σ = 3 and the
// polygons painted at grey 150 (paint / floor ≈ 1.35, worn paint). `truth` is 255 on paint.
cv::Mat draw(const std::vector<Polygon>& polygons, cv::Mat* truth) {
  cv::Mat paint = cv::Mat::zeros(kHeight, kWidth, CV_8UC1);
  for (const Polygon& polygon : polygons) {
    std::vector<cv::Point> px;
    for (const cv::Point2d& p : polygon) {
      px.emplace_back(cvRound(p.x / kMpp), cvRound(p.y / kMpp));
    }
    cv::fillPoly(paint, std::vector<std::vector<cv::Point>>{px}, 255, cv::LINE_8);
  }
  cv::Mat grey(kHeight, kWidth, CV_32F);
  for (int r = 0; r < kHeight; ++r) {
    for (int c = 0; c < kWidth; ++c) {
      const double gain = 0.85 + 0.3 * c / kWidth;
      grey.at<float>(r, c) = static_cast<float>(gain * (paint.at<uint8_t>(r, c) ? 150 : 110));
    }
  }
  cv::Mat noise(kHeight, kWidth, CV_32F);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 3.0);
  cv::Mat grey8;
  cv::Mat(grey + noise).convertTo(grey8, CV_8U);
  cv::Mat bgr;
  cv::cvtColor(grey8, bgr, cv::COLOR_GRAY2BGR);
  *truth = paint;
  return bgr;
}

// Share of the painted pixels labelled `cls`, and of the floor pixels labelled anything else
// than background.
struct Scores {
  double hit = 0.0;
  double false_paint = 0.0;
};

Scores score(const cv::Mat& labels, const cv::Mat& truth, int cls) {
  const double painted = cv::countNonZero(truth);
  const double floor = truth.total() - painted;
  Scores s;
  s.hit = cv::countNonZero((labels == cls) & truth) / painted;
  s.false_paint = cv::countNonZero((labels != 0) & (truth == 0)) / floor;
  return s;
}

ClassicalOptions options() {
  ClassicalOptions o;
  o.metres_per_pixel = kMpp;
  return o;
}

void expect_class(const std::vector<Polygon>& polygons, int cls) {
  cv::Mat truth;
  const cv::Mat bev = draw(polygons, &truth);
  ClassicalSegmenter segmenter(options());
  const Scores s = score(segmenter.segment(bev), truth, cls);
  EXPECT_GE(s.hit, 0.8) << "class " << cls;
  EXPECT_LE(s.false_paint, 0.002) << "class " << cls;
}

TEST(ClassicalSegmenter, LaneLinesAreLaneLines) {
  // A solid 0.15 m line and 3 m dashes with 3 m gaps, along the image.
  std::vector<Polygon> p = {rect(3.0, 0.5, 3.15, 16.5)};
  for (double y = 0.5; y < 16.0; y += 6.0) {
    p.push_back(rect(9.0, y, 9.15, y + 3.0));
  }
  expect_class(p, 1);
}

TEST(ClassicalSegmenter, SlotOutlinesAreSlotLines) {
  // A back line with five 5.3 m separators at 2.5 m pitch (a comb), lines 0.15 m wide.
  std::vector<Polygon> p = {rect(1.0, 2.0, 11.15, 2.15)};
  for (int k = 0; k < 5; ++k) {
    p.push_back(rect(1.0 + 2.5 * k, 2.0, 1.15 + 2.5 * k, 7.3));
  }
  // Separators of another row whose back line is worn away: parallel at the slot pitch.
  for (int k = 0; k < 4; ++k) {
    p.push_back(rect(1.0 + 2.5 * k, 9.5, 1.15 + 2.5 * k, 14.8));
  }
  expect_class(p, 2);
}

TEST(ClassicalSegmenter, ZebraStripesAreZebra) {
  std::vector<Polygon> p;
  for (int k = 0; k < 6; ++k) {
    p.push_back(rect(1.5 + 0.9 * k, 6.0, 1.95 + 0.9 * k, 9.0));
  }
  expect_class(p, 3);
}

TEST(ClassicalSegmenter, ArrowsAreArrows) {
  // arrow_shapes.cpp: shaft half width 0.15 m, head half width 0.45 m, head 1.1 m; 5 m long,
  // pointing up the image, and a left-turn arrow beside it.
  const double x = 3.0, y0 = 13.0, len = 5.0;
  Polygon straight = {{x - 0.15, y0}, {x - 0.15, y0 - len + 1.1}, {x - 0.45, y0 - len + 1.1},
                      {x, y0 - len},  {x + 0.45, y0 - len + 1.1}, {x + 0.15, y0 - len + 1.1},
                      {x + 0.15, y0}};
  const double xl = 9.0, b = y0 - len + 0.45;
  Polygon left = {{xl - 0.15, y0},      {xl - 0.15, b - 0.15}, {xl - 1.0, b - 0.15},
                  {xl - 1.0, b - 0.45}, {xl - 2.1, b},         {xl - 1.0, b + 0.45},
                  {xl - 1.0, b + 0.15}, {xl + 0.15, b + 0.15}, {xl + 0.15, y0}};
  expect_class({straight, left}, 4);
}

TEST(ClassicalSegmenter, StopLinesAndTextAreOtherPaint) {
  // A 0.35 m stop line across half an aisle, and "P" of text_glyphs.cpp (5 x 3 cells of
  // 0.6 x 0.225 m, 3 m high) and "EL" (1.8 m high: cells 0.36 x 0.135 m).
  std::vector<Polygon> p = {rect(1.0, 2.0, 3.6, 2.35)};
  auto glyph = [&](const int rows[5], double x0, double y0, double cell_h) {
    const double cell_w = 0.375 * cell_h;
    for (int r = 0; r < 5; ++r) {
      for (int c = 0; c < 3; ++c) {
        if ((rows[r] >> (2 - c)) & 1) {
          p.push_back(
              rect(x0 + c * cell_w, y0 + r * cell_h, x0 + (c + 1) * cell_w, y0 + (r + 1) * cell_h));
        }
      }
    }
  };
  const int kP[5] = {7, 5, 7, 4, 4}, kE[5] = {7, 4, 7, 4, 7}, kL[5] = {4, 4, 4, 4, 7};
  glyph(kP, 6.0, 4.0, 0.6);
  glyph(kE, 3.0, 10.0, 0.36);
  glyph(kL, 3.0 + 4.3 * 0.135, 10.0, 0.36);
  expect_class(p, 5);
}

TEST(ClassicalSegmenter, UnseenPixelsAreIgnoredAndDoNotCreatePaint) {
  cv::Mat truth;
  cv::Mat bev = draw({}, &truth);
  // The ego rectangle and a corner outside every camera, exactly black.
  bev(cv::Rect(250, 300, 180, 220)).setTo(cv::Scalar::all(0));
  bev(cv::Rect(0, 0, 120, 90)).setTo(cv::Scalar::all(0));
  ClassicalSegmenter segmenter(options());
  const cv::Mat& labels = segmenter.segment(bev);
  EXPECT_EQ(cv::countNonZero(labels == 255), 180 * 220 + 120 * 90);
  EXPECT_EQ(cv::countNonZero((labels != 255) & (labels != 0)), 0);
}

TEST(ClassicalSegmenter, SameImageSameLabelsAtAnyScale) {
  cv::Mat truth;
  std::vector<Polygon> p;
  for (int k = 0; k < 6; ++k) {
    p.push_back(rect(1.5 + 0.9 * k, 6.0, 1.95 + 0.9 * k, 9.0));
  }
  p.push_back(rect(3.0, 0.5, 3.15, 16.5));
  const cv::Mat bev = draw(p, &truth);
  for (double scale : {1.0, 0.5, 0.35}) {
    ClassicalOptions o = options();
    o.scale = scale;
    ClassicalSegmenter a(o), b(o);
    const cv::Mat first = a.segment(bev).clone();
    EXPECT_EQ(cv::countNonZero(first != a.segment(bev)), 0) << scale;  // rerun, same instance
    EXPECT_EQ(cv::countNonZero(first != b.segment(bev)), 0) << scale;  // another instance
    const double found = cv::countNonZero((first != 0) & truth) / (1.0 * cv::countNonZero(truth));
    EXPECT_GE(found, 0.85) << scale;
  }
}

TEST(ClassicalSegmenter, SameLabelsWhateverOpenCvsThreadCount) {
  cv::Mat truth;
  std::vector<Polygon> p = {rect(3.0, 0.5, 3.15, 16.5)};
  for (int k = 0; k < 6; ++k) {
    p.push_back(rect(6.5 + 0.9 * k, 6.0, 6.95 + 0.9 * k, 9.0));
  }
  const cv::Mat bev = draw(p, &truth);
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);
  ClassicalSegmenter a(options());
  const cv::Mat one = a.segment(bev).clone();
  cv::setNumThreads(2);
  ClassicalSegmenter b(options());
  const cv::Mat two = b.segment(bev).clone();
  cv::setNumThreads(threads);
  EXPECT_EQ(cv::countNonZero(one != two), 0);
}

TEST(ClassicalSegmenter, BadOptionsNameEveryKey) {
  ClassicalOptions o = options();
  o.scale = 0.0;
  o.threshold_ratio = -1.0;
  o.slot_pitch_max_m = 1.0;
  try {
    ClassicalSegmenter s(o);
    FAIL() << "accepted bad options";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("parameter 'scale': expected in [0.1, 1], got 0"));
    EXPECT_THAT(e.what(), HasSubstr("parameter 'threshold_ratio'"));
    EXPECT_THAT(e.what(), HasSubstr("parameter 'slot_pitch_max_m'"));
  }
  o = options();
  o.floor_window_m = 0.05;  // under 3 processing pixels
  EXPECT_THROW(ClassicalSegmenter{o}, std::invalid_argument);
}

TEST(ClassicalSegmenter, RefusesNonBgrImages) {
  ClassicalSegmenter segmenter(options());
  try {
    segmenter.segment(cv::Mat(100, 100, CV_8UC1, cv::Scalar(0)));
    FAIL() << "accepted a grey image";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("expected a non-empty BGR8 image, got 100x100 of 1"));
  }
  EXPECT_THROW(segmenter.segment(cv::Mat()), std::invalid_argument);
}

}  // namespace
