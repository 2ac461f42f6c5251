// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The lut_stitcher's speed against its natural baseline, in one run on one core: the rig of
// configs/rigs/sim_garage.yaml (four 1280 x 960 kannala_brandt fisheyes -> the 1354 x 1632 BEV;
// camera models from the build tree's plugins), images of uniform noise (fixed seed):
//   BM_FullCanvasRemap   one cv::remap of one camera over the whole BEV canvas (INTER_LINEAR,
//                        maps CV_16SC2 + CV_16UC1 interpolation table, 8UC3, BORDER_CONSTANT)
//   BM_Stitch            LutStitcher::stitch of the four cameras, gain compensation on
//   BM_StitchNoGain      the same with gain_compensation off
//   BM_StitchTableBuild  computing the lookup table (once per run in the pipeline)
// Each frame is timed alone; after the runs the program prints the medians over >= 50 frames
// and the ratio stitch / remap (issue 6: <= 1.5). cv::setNumThreads(1) is called first; pin the
// process to one core as well:
//   cmake --build build/release --target avm_stitcher_benchmark
//   taskset -c 0 build/release/benchmarks/avm_stitcher_benchmark
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "framework/config/registry_plugin_schemas.h"
#include "framework/rig/rig_loader.h"
#include "framework/rig/sdk_rig.h"
#include "plugins/avm/lut_stitcher/lut_stitcher.h"
#include "tests/plugins/avm/lut_stitcher/rig_stitcher.h"

namespace avm::stitch {
namespace {

constexpr int kFrames = 60;  // timed frames per benchmark (medians need >= 50)

struct Setup {
  sdk::Rig rig;
  std::vector<cv::Mat> images;
  cv::Mat map1, map2;  // the front camera's full-canvas remap tables

  Setup() {
    const config::RegistryPluginSchemas schemas(testing::build_tree_registry());
    rig = rig::to_sdk_rig(
        rig::load_rig(std::string(AVM_SOURCE_DIR) + "/configs/rigs/sim_garage.yaml", {}, &schemas)
            .rig);
    cv::RNG rng(12345);
    for (const sdk::RigCamera& c : rig.cameras) {
      cv::Mat image(c.height, c.width, CV_8UC3);
      rng.fill(image, cv::RNG::UNIFORM, 0, 256);
      images.push_back(image);
    }
  }
};

Setup& setup() {
  static Setup instance;
  return instance;
}

std::map<std::string, std::vector<double>>& frame_ms() {
  static std::map<std::string, std::vector<double>> times;
  return times;
}

template <typename Body>
void timed_frames(benchmark::State& state, const std::string& name, Body body) {
  std::vector<double>& times = frame_ms()[name];
  times.clear();
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    body();
    const auto t1 = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(seconds);
    times.push_back(1e3 * seconds);
  }
}

double median(std::vector<double> v) {
  if (v.empty()) {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void BM_FullCanvasRemap(benchmark::State& state) {
  Setup& s = setup();
  if (s.map1.empty()) {
    testing::RigStitcher front = testing::make_rig_stitcher(s.rig, StitcherOptions{});
    const CameraMap& map = front.stitcher->camera_maps()[0];
    cv::Mat coords = map.coords.clone();
    coords.setTo(cv::Scalar(-10.0f, -10.0f), map.valid == 0);  // unseen: outside, black
    cv::convertMaps(coords, cv::Mat(), s.map1, s.map2, CV_16SC2);
  }
  cv::Mat out(s.rig.bev.height_px, s.rig.bev.width_px, CV_8UC3);
  timed_frames(state, "remap", [&] {
    cv::remap(s.images[0], out, s.map1, s.map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    benchmark::DoNotOptimize(out.data);
  });
}

void stitch_frames(benchmark::State& state, const std::string& name, bool gains) {
  Setup& s = setup();
  StitcherOptions options;
  options.gain_compensation = gains;
  testing::RigStitcher st = testing::make_rig_stitcher(s.rig, options);
  timed_frames(state, name, [&] {
    const cv::Mat& bev = st.stitcher->stitch(s.images);
    benchmark::DoNotOptimize(bev.data);
  });
}

void BM_Stitch(benchmark::State& state) { stitch_frames(state, "stitch", true); }
void BM_StitchNoGain(benchmark::State& state) { stitch_frames(state, "stitch_no_gain", false); }

void BM_StitchTableBuild(benchmark::State& state) {
  Setup& s = setup();
  for (auto _ : state) {
    testing::RigStitcher st = testing::make_rig_stitcher(s.rig, StitcherOptions{});
    benchmark::DoNotOptimize(st.stitcher.get());
  }
}

BENCHMARK(BM_FullCanvasRemap)->Iterations(kFrames)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Stitch)->Iterations(kFrames)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StitchNoGain)->Iterations(kFrames)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StitchTableBuild)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace avm::stitch

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  const avm::stitch::Setup& s = avm::stitch::setup();
  std::printf(
      "stitcher benchmark: rig configs/rigs/sim_garage.yaml, %zu cameras %dx%d -> BEV %dx%d "
      "(%.6f m/px); lut_stitcher defaults (sectors, blend_width_m 0.4, gains on); "
      "1 thread, cv::setNumThreads(1) (run under taskset -c 0); %d frames each; "
      "OpenCV %s\n",
      s.rig.cameras.size(), s.rig.cameras[0].width, s.rig.cameras[0].height, s.rig.bev.width_px,
      s.rig.bev.height_px, s.rig.bev.metres_per_pixel, avm::stitch::kFrames, CV_VERSION);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  auto& times = avm::stitch::frame_ms();
  const double remap = avm::stitch::median(times["remap"]);
  const double stitch = avm::stitch::median(times["stitch"]);
  const double no_gain = avm::stitch::median(times["stitch_no_gain"]);
  std::printf(
      "RESULT stitcher_benchmark frames=%zu remap_median_ms=%.3f stitch_median_ms=%.3f "
      "stitch_no_gain_median_ms=%.3f ratio=%.3f\n",
      times["stitch"].size(), remap, stitch, no_gain, remap > 0 ? stitch / remap : 0.0);
  return 0;
}
