// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Accuracy of the `classical` segmenter plugin (default parameters, created with the true rig)
// on simulated flare-heavy BEV frames (tests/data/sim/sim_small.yaml: 677 x 816 BEV at
// 0.021 m/px; frames every 2 s over 40 s of the drive; flare-heavy: >= 5 % of the seen floor
// in the flare mask), per-class IoU by framework/eval/segmentation.h (truth 255 skipped), on
// the flare-free BEV (the ceiling of what flare removal can give) and on the flared BEV.
//
// Held out: the thresholds were chosen on seeds 3 and 4 of the 80 x 50 m garage (training);
// the bounds are on seeds 21 and 22 of that garage and seed 23 of a 110 x 64 m garage (another
// layout: more aisles, other templates). Bounds per the project's rule (measured − 20 % of
// (1 − measured)); the measured values are in the comments.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"
#include "framework/eval/segmentation.h"
#include "tests/support/sim_frames.h"

namespace {

using avm::eval::ConfusionMatrix;
using avm::eval::LabelImageView;
using avm::eval::SegmentationMetrics;

constexpr const char* kClassNames[] = {"background", "lane", "slot", "zebra", "arrow", "other"};

struct Evaluation {
  ConfusionMatrix flare_free;
  ConfusionMatrix flared;
  int frames = 0;
};

LabelImageView label_view(const cv::Mat& m) {
  return LabelImageView{m.data, m.cols, m.rows, m.step[0]};
}

// Segments the flare-heavy frames of the drive of `overrides` into `e`.
void evaluate(const std::vector<std::string>& overrides, Evaluation* e) {
  avm::testing::SimFrameOptions o;
  o.config = std::string(AVM_TEST_DATA_DIR) + "/sim/sim_small.yaml";
  o.overrides = overrides;
  // One BEV frame every 2 s: only the frames kept are rendered.
  o.overrides.push_back("source.params.max_duration_s=41");
  o.overrides.push_back("source.params.camera_rate_hz=0.5");
  o.overrides.push_back("source.params.streams=[bev, ground_truth, truth_images]");
  o.threads = 2;
  const avm::testing::SimRun run = avm::testing::simulate_frames(o);
  ASSERT_GE(run.frames.size(), 20U);

  avm::plugin::InstanceOptions instance;
  instance.rig = run.true_rig;
  const auto plugin = avm::testing::build_tree_registry().create(AVM_FAMILY_SEGMENTER, "classical",
                                                                 avm::sdk::ParamSet(), instance);
  const auto segmenter = plugin.client<avm::sdk::Segmenter, avm_segmenter_table>();
  for (const avm::testing::SimFrame& frame : run.frames) {
    const cv::Mat seen = frame.labels != 255;
    const double flare_share =
        cv::countNonZero(frame.flare_mask & seen) / std::max(1.0, 1.0 * cv::countNonZero(seen));
    if (flare_share < 0.05) {
      continue;
    }
    ++e->frames;
    const cv::Mat free_labels = avm::testing::mat_of(
        segmenter.segment(avm::testing::view_of(frame.flare_free, AVM_PIXEL_BGR8)));
    e->flare_free.accumulate(label_view(frame.labels), label_view(free_labels));
    const cv::Mat flared_labels =
        avm::testing::mat_of(segmenter.segment(avm::testing::view_of(frame.bev, AVM_PIXEL_BGR8)));
    e->flared.accumulate(label_view(frame.labels), label_view(flared_labels));
  }
}

void merge(const ConfusionMatrix& from, ConfusionMatrix* into) {
  for (int t = 0; t < from.num_classes(); ++t) {
    for (int p = 0; p < from.num_classes(); ++p) {
      into->add(t, p, from.count(t, p));
    }
    into->add(t, 255, from.invalid_predictions(t));
  }
}

SegmentationMetrics print(const char* name, const char* input, int frames,
                          const ConfusionMatrix& confusion) {
  const SegmentationMetrics m = avm::eval::compute_segmentation_metrics(confusion);
  std::printf("%-9s %-10s frames %2d  mIoU %.3f |", name, input, frames, m.mean_marking_iou);
  for (size_t c = 0; c < m.iou.size(); ++c) {
    std::printf(" %s %.3f", kClassNames[c], m.iou[c]);
  }
  std::printf("\n");
  return m;
}

// The training seeds, as a regression check of the tuning (measured flare-free mIoU 0.527,
// flared 0.353; the same bound rule).
TEST(ClassicalAccuracy, TrainingSeeds) {
  Evaluation all;
  for (const char* seed : {"3", "4"}) {
    Evaluation e;
    evaluate({std::string("source.params.seed=") + seed}, &e);
    merge(e.flare_free, &all.flare_free);
    merge(e.flared, &all.flared);
    all.frames += e.frames;
  }
  const SegmentationMetrics free = print("training", "flare-free", all.frames, all.flare_free);
  const SegmentationMetrics flared = print("training", "flared", all.frames, all.flared);
  EXPECT_GE(free.mean_marking_iou, 0.432);
  EXPECT_GE(flared.mean_marking_iou, 0.224);
}

// Measured when the test landed (build/h3/tests/seg_classical_accuracy_test, Release):
//   held-out flare-free  mIoU 0.473 | background 0.970 lane 0.495 slot 0.489 zebra 0.620
//                        arrow 0.526 other 0.236
//   held-out flared      mIoU 0.309 | background 0.959 lane 0.295 slot 0.392 zebra 0.325
//                        arrow 0.368 other 0.167
//   (training, seeds 3 and 4: flare-free mIoU 0.527, flared 0.353)
// Bounds: measured − 20 % of (1 − measured).
TEST(ClassicalAccuracy, HeldOutSeedsAndLayout) {
  const std::vector<std::pair<const char*, std::vector<std::string>>> sets = {
      {"seed21", {"source.params.seed=21"}},
      {"seed22", {"source.params.seed=22"}},
      {"layout23",
       {"source.params.seed=23", "source.params.garage_length_m=110",
        "source.params.garage_width_m=64"}}};
  Evaluation all;
  for (const auto& [name, overrides] : sets) {
    Evaluation e;
    evaluate(overrides, &e);
    merge(e.flare_free, &all.flare_free);
    merge(e.flared, &all.flared);
    all.frames += e.frames;
    print(name, "flare-free", e.frames, e.flare_free);
    print(name, "flared", e.frames, e.flared);
  }
  const SegmentationMetrics free = print("held-out", "flare-free", all.frames, all.flare_free);
  const SegmentationMetrics flared = print("held-out", "flared", all.frames, all.flared);
  EXPECT_GE(all.frames, 50);
  EXPECT_GE(free.mean_marking_iou, 0.368);
  EXPECT_GE(free.background_iou, 0.964);
  EXPECT_GE(free.iou[1], 0.394);  // lane line
  EXPECT_GE(free.iou[2], 0.387);  // parking-slot line
  EXPECT_GE(free.iou[3], 0.544);  // zebra
  EXPECT_GE(free.iou[4], 0.431);  // arrow
  EXPECT_GE(free.iou[5], 0.083);  // other paint
  EXPECT_GE(flared.mean_marking_iou, 0.171);
  EXPECT_GE(flared.background_iou, 0.951);
}

}  // namespace
