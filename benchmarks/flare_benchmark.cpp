// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `specular` flare remover's cost per BEV frame, on one core (cv::setNumThreads(1); run the
// program under `taskset -c 0`), through the plugin's C table as the pipeline calls it:
//   BM_SpecularSmall  677 x 816 BEV (tests/data/sim/sim_small.yaml, seed 11, the resolution the
//                     accuracy tests use), 60 simulated frames cycled
//   BM_SpecularFull   1354 x 1632 BEV (configs/default.yaml, seed 1), 12 frames cycled
// Each iteration removes flares from one frame; the counters give the median and the 90th
// percentile over the iterations [ms] (run at least 60 iterations: --benchmark_min_time is
// overridden by Iterations below).
//
//   cmake --build build/release --target avm_flare_benchmark specular garage_sim kannala_brandt
//   taskset -c 0 build/release/benchmarks/avm_flare_benchmark
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"
#include "framework/plugin/plugin_registry.h"
#include "tests/support/build_tree_registry.h"
#include "tests/support/sim_frames.h"

namespace {

using avm::testing::SimRun;

SimRun simulate(const std::string& config, std::vector<std::string> overrides, int every_n,
                int max_frames) {
  avm::testing::SimFrameOptions o;
  o.config = config;
  overrides.push_back("source.params.streams=[bev, ground_truth, truth_images]");
  o.overrides = overrides;
  o.every_n = every_n;
  o.max_frames = max_frames;
  o.threads = 1;
  return avm::testing::simulate_frames(o);
}

const SimRun& small_run() {
  static const SimRun run =
      simulate(std::string(AVM_SOURCE_DIR) + "/tests/data/sim/sim_small.yaml",
               {"source.params.seed=11", "source.params.max_duration_s=16"}, 2, 60);
  return run;
}

const SimRun& full_run() {
  static const SimRun run = simulate(std::string(AVM_SOURCE_DIR) + "/configs/default.yaml",
                                     {"source.params.max_duration_s=20"}, 15, 12);
  return run;
}

void run_remover(benchmark::State& state, const SimRun& run) {
  avm::plugin::InstanceOptions o;
  o.rig = run.true_rig;
  const avm::plugin::PluginInstance instance = avm::testing::build_tree_registry().create(
      AVM_FAMILY_FLARE_REMOVER, "specular", avm::sdk::ParamSet{}, o);
  const auto remover = instance.client<avm::sdk::FlareRemover, avm_flare_remover_table>();
  std::vector<double> ms;
  size_t i = 0;
  for (auto _ : state) {
    const avm::testing::SimFrame& frame = run.frames[i++ % run.frames.size()];
    const avm_image_view view = avm::testing::view_of(frame.bev, AVM_PIXEL_BGR8, frame.stamp_ns);
    const auto t0 = std::chrono::steady_clock::now();
    const avm::sdk::FlareRemoval out = remover.remove(view);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    benchmark::DoNotOptimize(out.bev.data);
  }
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p90_ms"] = ms[ms.size() * 9 / 10];
  state.counters["frames"] = static_cast<double>(run.frames.size());
  state.SetLabel(std::to_string(run.frames.front().bev.cols) + "x" +
                 std::to_string(run.frames.front().bev.rows));
}

void BM_SpecularSmall(benchmark::State& state) { run_remover(state, small_run()); }
void BM_SpecularFull(benchmark::State& state) { run_remover(state, full_run()); }

BENCHMARK(BM_SpecularSmall)->Iterations(120)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SpecularFull)->Iterations(60)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  cv::setNumThreads(1);
  const SimRun& small = small_run();
  const SimRun& full = full_run();
  benchmark::AddCustomContext("threads", "cv::setNumThreads(1); run under taskset -c 0");
  benchmark::AddCustomContext("plugin", "specular, default parameters, the true rig");
  benchmark::AddCustomContext("small", "sim_small.yaml seed 11, every 2nd BEV frame: " +
                                           std::to_string(small.frames.size()) + " frames of " +
                                           std::to_string(small.true_rig->bev.width_px) + "x" +
                                           std::to_string(small.true_rig->bev.height_px));
  benchmark::AddCustomContext(
      "full", "default.yaml seed 1, every 15th BEV frame: " + std::to_string(full.frames.size()) +
                  " frames of " + std::to_string(full.true_rig->bev.width_px) + "x" +
                  std::to_string(full.true_rig->bev.height_px));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
