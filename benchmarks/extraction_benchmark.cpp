// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Time per frame of the kernel's semantic extraction (framework/frontend/semantic_extractor.h,
// paper Eq. 3-4) on one core, on the simulator's truth label images (one a second over 64 s
// of the drive), with the default configuration (pixel_stride 2, max_points 20000):
//   BM_Extract/full:0  tests/data/sim/sim_small.yaml, 677 x 816 (the accuracy tests' resolution)
//   BM_Extract/full:1  configs/default.yaml, 1354 x 1632 (the demo)
// Each repetition extracts the next frame; the median over 60 repetitions is the figure. The
// configuration and the mean points per frame are printed first.
//
//   cmake --build build/release --target avm_extraction_benchmark
//   taskset -c 0 build/release/benchmarks/avm_extraction_benchmark
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "framework/frontend/semantic_extractor.h"
#include "tests/support/sim_frames.h"

namespace {

constexpr int kRepetitions = 60;

struct Frames {
  std::vector<cv::Mat> labels;
  avm::rig::BevGeometry bev;
};

const Frames& frames(bool full) {
  static std::unique_ptr<Frames> cache[2];
  std::unique_ptr<Frames>& f = cache[full ? 1 : 0];
  if (!f) {
    avm::testing::SimFrameOptions o;
    o.config = full ? std::string(AVM_SOURCE_DIR) + "/configs/default.yaml"
                    : std::string(AVM_SOURCE_DIR) + "/tests/data/sim/sim_small.yaml";
    o.overrides = {"source.params.max_duration_s=64", "source.params.camera_rate_hz=1",
                   "source.params.streams=[bev, truth_images]"};
    const avm::testing::SimRun run = avm::testing::simulate_frames(o);
    f = std::make_unique<Frames>();
    const avm::sdk::BevGeometry& g = run.true_rig->bev;
    f->bev = avm::rig::BevGeometry{
        g.width_px, g.height_px, g.metres_per_pixel, {g.base_link_px[0], g.base_link_px[1]}};
    for (const avm::testing::SimFrame& frame : run.frames) {
      f->labels.push_back(frame.labels);
    }
    avm::frontend::SemanticExtractor extractor(f->bev, {});
    double points = 0.0;
    for (const cv::Mat& m : f->labels) {
      points +=
          static_cast<double>(extractor.extract(avm::testing::view_of(m, AVM_PIXEL_LABEL8)).count);
    }
    std::printf("%s: %zu truth label images %dx%d (%s), %.0f points per frame\n",
                full ? "full" : "small", f->labels.size(), g.width_px, g.height_px,
                o.config.c_str(), points / static_cast<double>(f->labels.size()));
  }
  return *f;
}

void BM_Extract(benchmark::State& state) {
  const Frames& f = frames(state.range(0) != 0);
  avm::frontend::SemanticExtractor extractor(f.bev, {});
  extractor.extract(avm::testing::view_of(f.labels[0], AVM_PIXEL_LABEL8));  // buffers allocated
  size_t next = 0;
  for (auto _ : state) {
    const avm_point_cloud_view cloud = extractor.extract(
        avm::testing::view_of(f.labels[next++ % f.labels.size()], AVM_PIXEL_LABEL8));
    benchmark::DoNotOptimize(cloud.points);
  }
  state.SetLabel(std::to_string(f.bev.width_px) + "x" + std::to_string(f.bev.height_px));
}
BENCHMARK(BM_Extract)
    ->ArgName("full")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(1)
    ->Repetitions(kRepetitions)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  const avm::frontend::ExtractionParams d;
  std::printf(
      "semantic extraction benchmark (one thread; run under taskset -c 0): pixel_stride %d, "
      "max_points %d, %d classes; median of %d repetitions of one frame\n",
      d.pixel_stride, d.max_points, d.class_count, kRepetitions);
  frames(false);
  frames(true);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
