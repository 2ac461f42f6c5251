// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Time per BEV frame of the `classical` segmenter's core (ClassicalSegmenter::segment, default
// options at the rig's scale) on one core: cv::setNumThreads(1), run under `taskset -c 0`.
// Frames come from the garage simulator (flared BEV, one a second over 64 s of the drive):
//   BM_Segment/small  tests/data/sim/sim_small.yaml, 677 x 816 at 0.021 m/px (the accuracy
//                     test's resolution and data)
//   BM_Segment/full   configs/default.yaml, 1354 x 1632 at 0.010524 m/px (the demo)
// Each repetition segments the next frame (cycling over them); the median over 60
// repetitions is the figure. The configuration is printed first.
//
//   cmake --build build/release --target avm_segmenter_benchmark
//   taskset -c 0 build/release/benchmarks/avm_segmenter_benchmark
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "plugins/segmenters/classical/classical_segmenter.h"
#include "tests/support/sim_frames.h"

namespace {

constexpr int kRepetitions = 60;

struct Frames {
  std::vector<cv::Mat> bev;
  double metres_per_pixel = 0.0;
};

const Frames& frames(bool full) {
  static std::unique_ptr<Frames> cache[2];
  std::unique_ptr<Frames>& f = cache[full ? 1 : 0];
  if (!f) {
    avm::testing::SimFrameOptions o;
    o.config = full ? std::string(AVM_SOURCE_DIR) + "/configs/default.yaml"
                    : std::string(AVM_SOURCE_DIR) + "/tests/data/sim/sim_small.yaml";
    o.overrides = {"source.params.max_duration_s=64", "source.params.camera_rate_hz=1",
                   "source.params.streams=[bev, ground_truth, truth_images]"};
    o.threads = 1;
    const avm::testing::SimRun run = avm::testing::simulate_frames(o);
    f = std::make_unique<Frames>();
    f->metres_per_pixel = run.true_rig->bev.metres_per_pixel;
    for (const avm::testing::SimFrame& frame : run.frames) {
      f->bev.push_back(frame.bev);
    }
    std::printf("%s: %zu frames %dx%d at %.6f m/px (%s)\n", full ? "full" : "small", f->bev.size(),
                f->bev[0].cols, f->bev[0].rows, f->metres_per_pixel, o.config.c_str());
  }
  return *f;
}

void BM_Segment(benchmark::State& state) {
  const Frames& f = frames(state.range(0) != 0);
  avm::seg::ClassicalOptions options;
  options.metres_per_pixel = f.metres_per_pixel;
  avm::seg::ClassicalSegmenter segmenter(options);
  segmenter.segment(f.bev[0]);  // buffers allocated before timing
  static size_t next = 0;
  for (auto _ : state) {
    const cv::Mat& labels = segmenter.segment(f.bev[next++ % f.bev.size()]);
    benchmark::DoNotOptimize(labels.data);
  }
  state.SetLabel(std::to_string(f.bev[0].cols) + "x" + std::to_string(f.bev[0].rows) + " scale " +
                 std::to_string(options.scale));
}
BENCHMARK(BM_Segment)
    ->ArgName("full")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(1)
    ->Repetitions(kRepetitions)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  const avm::seg::ClassicalOptions d;
  std::printf(
      "classical segmenter benchmark: OpenCV %s, cv::getNumThreads() = %d (run under taskset -c "
      "0); default options: scale %.2f, full_resolution_boundaries %d, floor_window_m %.2f, "
      "threshold_ratio %.2f, threshold_offset %.1f; median of %d repetitions of one frame\n",
      CV_VERSION, cv::getNumThreads(), d.scale, d.full_resolution_boundaries ? 1 : 0,
      d.floor_window_m, d.threshold_ratio, d.threshold_offset, kRepetitions);
  frames(false);
  frames(true);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
