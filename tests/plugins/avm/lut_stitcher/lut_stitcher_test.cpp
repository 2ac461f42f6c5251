// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The lut_stitcher on the garage simulator: alignment against the simulator's own BEV with the
// true and the perturbed rig, gain compensation, determinism over thread budgets, bad inputs.
// Run: build/release/tests/avm_lut_stitcher_test (prints RESULT lines for docs/results.md).
#include "plugins/avm/lut_stitcher/lut_stitcher.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "framework/eval/bev_alignment.h"
#include "tests/plugins/avm/lut_stitcher/rig_stitcher.h"
#include "tests/support/sim_frames.h"

namespace avm::testing {
namespace {

using eval::align_tiles;
using eval::nonblack;
using eval::TileAlignment;

const std::string kSmallConfig = std::string(AVM_TEST_DATA_DIR) + "/sim/sim_small.yaml";

// sim_small (seed 3, 80 x 50 m garage), 6 s with cameras at 2 Hz: 11 frames at t = 0..5 s,
// the first six standing still, then driving.
const SimRun& small_run() {
  static const SimRun run = [] {
    SimFrameOptions o;
    o.config = kSmallConfig;
    o.overrides = {"source.params.camera_rate_hz=2"};
    o.threads = 2;
    return simulate_frames(o);
  }();
  return run;
}

struct Alignment {
  TileAlignment against_bev;         // the simulator's BEV (same cameras, same flares)
  TileAlignment against_flare_free;  // its flare-free twin
};

Alignment align_run(const SimRun& run, const sdk::Rig& rig) {
  const RigStitcher s = make_rig_stitcher(rig, stitch::StitcherOptions{});
  Alignment a;
  for (const SimFrame& f : run.frames) {
    const cv::Mat& bev = s.stitcher->stitch(f.cameras);
    a.against_bev.append(
        align_tiles(bev, s.stitcher->valid_mask(), f.bev, nonblack(f.bev), run.true_rig->bev));
    a.against_flare_free.append(align_tiles(bev, s.stitcher->valid_mask(), f.flare_free,
                                            nonblack(f.flare_free), run.true_rig->bev));
  }
  return a;
}

TEST(LutStitcher, TrueRigTilesAlignWithinTwoPixels) {
  const SimRun& run = small_run();
  ASSERT_EQ(run.frames.size(), 11u);
  ASSERT_EQ(run.frames[0].cameras.size(), 4u);
  const Alignment a = align_run(run, *run.true_rig);
  std::cout << a.against_bev.result_line("stitcher_true_rig_small_vs_bev") << "\n"
            << a.against_flare_free.result_line("stitcher_true_rig_small_vs_flare_free") << "\n";
  // Asserted against both references. The simulator's BEV (with flares) is what a perfect
  // stitcher outputs: our inputs are the same cameras' images with the same view-dependent
  // flares. The flare-free twin differs from our output by those flares; on 2-D textured tiles
  // (framework/eval/bev_alignment.h) they do not move the correlation peak.
  // Measured (seed 3, sim_small, 11 frames, camera_rate_hz 2): vs BEV 50/50 tiles within 2 px,
  // p95 0.92 px; vs flare-free 68/68, p95 1.08 px. Fractions: the 95 %; p95 at 1.4x.
  EXPECT_GE(a.against_bev.tiles(), 40);
  EXPECT_GE(a.against_bev.fraction_within(2.0), 0.95);
  EXPECT_LE(a.against_bev.quantile(0.95), 1.3);
  EXPECT_GE(a.against_flare_free.tiles(), 50);
  EXPECT_GE(a.against_flare_free.fraction_within(2.0), 0.95);
  EXPECT_LE(a.against_flare_free.quantile(0.95), 1.5);
}

TEST(LutStitcher, FullResolutionTrueRigTilesAlign) {
  SimFrameOptions o;
  o.config = kSmallConfig;
  o.overrides = {
      "source.params.rig=" + std::string(AVM_SOURCE_DIR) + "/configs/rigs/sim_garage.yaml",
      "source.params.camera_rate_hz=0.5", "source.params.max_duration_s=6.5",
      "source.params.streams=[cameras, bev, truth_images]"};
  o.threads = 2;
  o.max_frames = 3;
  const SimRun run = simulate_frames(o);
  ASSERT_EQ(run.frames.size(), 3u);
  ASSERT_EQ(run.frames[0].bev.cols, 1354);
  const Alignment a = align_run(run, *run.true_rig);
  if (const char* dir = std::getenv("AVM_STITCH_DUMP_DIR")) {  // to look at by eye
    const RigStitcher s = make_rig_stitcher(*run.true_rig, stitch::StitcherOptions{});
    cv::imwrite(std::string(dir) + "/stitched.png", s.stitcher->stitch(run.frames[2].cameras));
    cv::imwrite(std::string(dir) + "/simulator_bev.png", run.frames[2].bev);
  }
  std::cout << a.against_bev.result_line("stitcher_true_rig_full_vs_bev") << "\n"
            << a.against_flare_free.result_line("stitcher_true_rig_full_vs_flare_free") << "\n";
  // Measured (seed 3, the paper's resolution, 3 frames at t = 0, 2, 4 s): vs BEV 46/46 tiles
  // within 2 px, p95 0.17 px; vs flare-free 48/49, p95 0.39 px.
  EXPECT_GE(a.against_bev.tiles(), 35);
  EXPECT_GE(a.against_bev.fraction_within(2.0), 0.95);
  EXPECT_LE(a.against_bev.quantile(0.95), 0.23);
  EXPECT_GE(a.against_flare_free.fraction_within(2.0), 0.95);
  EXPECT_LE(a.against_flare_free.quantile(0.95), 0.54);
}

TEST(LutStitcher, PerturbedRigIsReported) {
  const SimRun& run = small_run();
  const Alignment a = align_run(run, *run.pipeline_rig);
  std::cout << a.against_bev.result_line("stitcher_perturbed_rig_small_vs_bev") << "\n"
            << a.against_flare_free.result_line("stitcher_perturbed_rig_small_vs_flare_free")
            << "\n";
  EXPECT_GT(a.against_bev.tiles(), 0);
}

// Band means of camera `c` against each neighbour after gains: g_c I_cb / (g_b I_bc).
std::vector<double> band_ratios(const stitch::LutStitcher& s, int c) {
  std::vector<double> ratios;
  for (const stitch::BandOverlap& o : s.band_overlaps()) {
    const double ga = s.gains()[o.a] * o.mean_a;
    const double gb = s.gains()[o.b] * o.mean_b;
    if (o.a == c) {
      ratios.push_back(ga / gb);
    } else if (o.b == c) {
      ratios.push_back(gb / ga);
    }
  }
  return ratios;
}

TEST(LutStitcher, GainCompensationEvensOutADarkenedCamera) {
  const SimRun& run = small_run();
  std::vector<cv::Mat> images = run.frames.back().cameras;
  images[1].convertTo(images[1], -1, 0.8);  // the left camera 20 % darker
  stitch::StitcherOptions off;
  off.gain_compensation = false;
  const RigStitcher plain = make_rig_stitcher(*run.true_rig, off);
  const RigStitcher compensated = make_rig_stitcher(*run.true_rig, stitch::StitcherOptions{});
  plain.stitcher->stitch(images);
  compensated.stitcher->stitch(images);
  const std::vector<double> before = band_ratios(*plain.stitcher, 1);
  const std::vector<double> after = band_ratios(*compensated.stitcher, 1);
  ASSERT_EQ(before.size(), 2u);  // bands with front and rear
  ASSERT_EQ(after.size(), 2u);
  for (size_t i = 0; i < after.size(); ++i) {
    std::cout << "band ratio left/neighbour " << i << ": " << before[i] << " -> " << after[i]
              << " (gains";
    for (double g : compensated.stitcher->gains()) {
      std::cout << " " << g;
    }
    std::cout << ")\n";
    EXPECT_LT(before[i], 0.85);
    // Measured (seed 3, frame at t = 5 s, defaults sigma_n 3, sigma_g 0.1): 0.751 -> 0.985
    // and 0.817 -> 0.980; bound at 1.4x the larger measured |1 - r| (0.020).
    EXPECT_NEAR(after[i], 1.0, 0.028);
  }
}

TEST(LutStitcher, OutputIsIdenticalForOneAndTwoThreads) {
  const SimRun& run = small_run();
  stitch::StitcherOptions one;
  stitch::StitcherOptions two;
  two.threads = 2;
  const RigStitcher a = make_rig_stitcher(*run.true_rig, one);
  const RigStitcher b = make_rig_stitcher(*run.true_rig, two);
  for (const SimFrame& f : run.frames) {
    const cv::Mat& x = a.stitcher->stitch(f.cameras);
    const cv::Mat& y = b.stitcher->stitch(f.cameras);
    ASSERT_EQ(x.total() * x.elemSize(), y.total() * y.elemSize());
    EXPECT_EQ(std::memcmp(x.data, y.data, x.total() * x.elemSize()), 0);
  }
  EXPECT_EQ(a.stitcher->gains(), b.stitcher->gains());
}

TEST(LutStitcher, UnseenAndEgoPixelsAreBlackAndInvalid) {
  const SimRun& run = small_run();
  const RigStitcher s = make_rig_stitcher(*run.true_rig, stitch::StitcherOptions{});
  const cv::Mat& bev = s.stitcher->stitch(run.frames[0].cameras);
  const cv::Mat invalid = s.stitcher->valid_mask() == 0;
  EXPECT_GT(cv::countNonZero(invalid), 0);
  EXPECT_EQ(cv::norm(bev, cv::NORM_INF, invalid), 0.0);
  // base_link's pixel is under the ego car.
  const auto px = run.true_rig->bev.pixel_from_base(1.0, 0.0);
  EXPECT_EQ(s.stitcher->valid_mask().at<uint8_t>(static_cast<int>(px[1]), static_cast<int>(px[0])),
            0);
}

}  // namespace
}  // namespace avm::testing
