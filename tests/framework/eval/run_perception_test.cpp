// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The run directory's perception summary: sampled labels and flare masks against their truth.
#include "framework/eval/run_perception.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace avm::eval {
namespace {

namespace fs = std::filesystem;

LabelImageView view_of(const cv::Mat& m) { return {m.data, m.cols, m.rows, m.step[0]}; }

void write(const fs::path& path, const cv::Mat& image) {
  fs::create_directories(path.parent_path());
  ASSERT_TRUE(cv::imwrite(path.string(), image));
}

TEST(MaskIou, CountsOnlyPixelsTheTruthDoesNotIgnore) {
  cv::Mat truth(4, 4, CV_8UC1, cv::Scalar(0)), predicted(4, 4, CV_8UC1, cv::Scalar(0));
  cv::Mat labels(4, 4, CV_8UC1, cv::Scalar(0));
  truth(cv::Rect(0, 0, 2, 4)) = 255;      // 8 px
  predicted(cv::Rect(1, 0, 2, 4)) = 255;  // 8 px, 4 shared
  MaskIou iou;
  iou.accumulate(view_of(truth), view_of(predicted), nullptr);
  EXPECT_DOUBLE_EQ(iou.iou(), 4.0 / 12.0);
  labels(cv::Rect(2, 0, 1, 4)) = 255;  // the column only the prediction has: ignored
  MaskIou ignoring;
  const LabelImageView ignore = view_of(labels);
  ignoring.accumulate(view_of(truth), view_of(predicted), &ignore);
  EXPECT_DOUBLE_EQ(ignoring.iou(), 4.0 / 8.0);
  EXPECT_TRUE(std::isnan(MaskIou().iou()));
  cv::Mat other(3, 4, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(iou.accumulate(view_of(truth), view_of(other), nullptr), std::invalid_argument);
}

TEST(RunPerception, ScoresSampledFramesThatHaveTruth) {
  const fs::path run = fs::path(::testing::TempDir()) / "run_perception";
  fs::remove_all(run);
  EXPECT_TRUE(evaluate_run_perception(run).not_evaluated.has_value());
  cv::Mat truth(10, 10, CV_8UC1, cv::Scalar(0));
  truth(cv::Rect(0, 0, 5, 10)) = 1;  // a lane line on the left half
  cv::Mat labels = truth.clone();
  labels(cv::Rect(0, 0, 5, 5)) = 2;  // half of it taken for a slot line
  write(run / "labels/100.png", labels);
  write(run / "truth/labels/100.png", truth);
  write(run / "labels/200.png", labels);  // no truth: not scored
  cv::Mat mask(10, 10, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(0, 0, 10, 2)) = 255;
  write(run / "flare_mask/100.png", mask);
  write(run / "truth/flare_mask/100.png", mask);
  const RunPerception p = evaluate_run_perception(run);
  ASSERT_FALSE(p.not_evaluated.has_value());
  EXPECT_EQ(p.frames, 1);
  EXPECT_DOUBLE_EQ(p.segmentation.iou[1], 0.5);  // 25 of 50 lane pixels, none extra
  EXPECT_DOUBLE_EQ(p.segmentation.iou[2], 0.0);
  ASSERT_TRUE(p.flare_mask_iou.has_value());
  EXPECT_DOUBLE_EQ(*p.flare_mask_iou, 1.0);
  EXPECT_NE(to_string(p).find("over 1 sampled frames; flare mask IoU 1.000"), std::string::npos)
      << to_string(p);

  write(run / "truth/labels/200.png", cv::Mat(9, 10, CV_8UC1, cv::Scalar(0)));
  EXPECT_THROW(evaluate_run_perception(run), std::runtime_error);
}

}  // namespace
}  // namespace avm::eval
