// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The garage simulator's throughput on the default garage (generate_world(WorldParams{}, 1):
// 220 × 110 m) and the default drive (plan_drive(world, DriveParams{}, 1)), with the rig of
// configs/rigs/sim_garage.yaml (kannala_brandt fisheyes created through the plugin registry):
//   BM_WorldBuild      generate_world
//   BM_ShaderBuild     the floor texture (paint mip pyramid, albedo), lighting; memory reported
//   BM_BevLookupBuild  the renderer's per-BEV-pixel tables (full BEV)
//   BM_Bev*            one AVM frame (bev, flare_free, flare_mask, labels) at states spread
//                      over the drive: full (1354×1632 from 1280×960 fisheyes) and small
//                      (677×816 from 640×480), at 1 and 2 threads
//   BM_Fisheye         the four fisheye images of one camera frame (640×480 and 1280×960)
//   BM_Imu, BM_Wheel   motion-sensor samples
// "Time" is wall time, "CPU" the whole process's CPU time (every thread), per iteration; the
// counters give frames (or samples) per wall second and CPU milliseconds per frame. Set
// AVM_SIM_DUMP_DIR to write the first frames' images there (to compare renderer versions).
//
//   cmake --build build/release --target avm_garage_sim_benchmark
//   build/release/benchmarks/avm_garage_sim_benchmark --benchmark_min_time=2
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "plugins/sources/garage_sim/sim/bev_renderer.h"
#include "plugins/sources/garage_sim/sim/fisheye_renderer.h"
#include "plugins/sources/garage_sim/sim/imu_simulator.h"
#include "plugins/sources/garage_sim/sim/route_planner.h"
#include "plugins/sources/garage_sim/sim/wheel_simulator.h"
#include "plugins/sources/garage_sim/sim/world_generator.h"
#include "tests/plugins/sources/garage_sim/render_test_support.h"

namespace avm::sim {
namespace {

constexpr int kStates = 32;  // vehicle states spread evenly over the drive

long max_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// Built once, on first use.
struct Garage {
  World world;
  std::unique_ptr<Trajectory> trajectory;
  std::unique_ptr<Shader> shader;
  std::vector<VehicleState> states;

  Garage() {
    world = generate_world(WorldParams{}, 1);
    trajectory = plan_drive(world, DriveParams{}, 1);
    shader = std::make_unique<Shader>(world, RenderParams{});
    const int64_t span = trajectory->end_ns() - trajectory->start_ns();
    for (int k = 0; k < kStates; ++k) {
      states.push_back(trajectory->state_at(trajectory->start_ns() + span * k / kStates));
    }
  }
};

Garage& garage() {
  static Garage instance;
  return instance;
}

const std::vector<SimCamera>& cameras(double scale) {
  static const std::vector<SimCamera> full = testing::sim_cameras(1.0);
  static const std::vector<SimCamera> small = testing::sim_cameras(0.5);
  return scale >= 1.0 ? full : small;
}

BevRenderer& bev_renderer(bool full) {
  static std::unique_ptr<BevRenderer> renderers[2];
  std::unique_ptr<BevRenderer>& r = renderers[full ? 1 : 0];
  if (!r) {
    r = std::make_unique<BevRenderer>(*garage().shader, cameras(full ? 1.0 : 0.5),
                                      testing::bev_geometry(full ? 1.0 : 0.5), 1);
  }
  return *r;
}

FisheyeRenderer& fisheye_renderer(bool full) {
  static std::unique_ptr<FisheyeRenderer> renderers[2];
  std::unique_ptr<FisheyeRenderer>& r = renderers[full ? 1 : 0];
  if (!r) {
    r = std::make_unique<FisheyeRenderer>(*garage().shader, cameras(full ? 1.0 : 0.5), 1);
  }
  return *r;
}

// Writes `image` as <AVM_SIM_DUMP_DIR>/<name>_<frame>.png for the first kDumpFrames frames.
constexpr uint64_t kDumpFrames = 3;
void dump(const std::string& name, uint64_t frame, const cv::Mat& image) {
  const char* dir = std::getenv("AVM_SIM_DUMP_DIR");
  if (dir != nullptr && frame < kDumpFrames) {
    cv::imwrite(std::string(dir) + "/" + name + "_" + std::to_string(frame) + ".png", image);
  }
}

void report_frames(benchmark::State& state, int64_t frames, double cpu_s) {
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.counters["cpu_ms/frame"] =
      1000.0 * cpu_s / static_cast<double>(std::max<int64_t>(1, frames));
}

double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void BM_WorldBuild(benchmark::State& state) {
  size_t markings = 0;
  for (auto _ : state) {
    const World world = generate_world(WorldParams{}, 1);
    markings = world.markings.size();
    benchmark::DoNotOptimize(markings);
  }
  state.counters["markings"] = static_cast<double>(markings);
}

void BM_ShaderBuild(benchmark::State& state) {
  const World& world = garage().world;
  size_t bytes = 0, tiles = 0;
  for (auto _ : state) {
    const Shader shader(world, RenderParams{});
    bytes = shader.texture().memory_bytes();
    tiles = shader.texture().tile_count(0);
  }
  state.counters["texture_MiB"] = static_cast<double>(bytes) / (1 << 20);
  state.counters["level0_tiles"] = static_cast<double>(tiles);
}

void BM_BevLookupBuild(benchmark::State& state) {
  const Shader& shader = *garage().shader;
  for (auto _ : state) {
    const BevRenderer renderer(shader, cameras(1.0), testing::bev_geometry(1.0), 1);
    benchmark::DoNotOptimize(renderer.lookup().camera.data());
  }
}

void BM_Bev(benchmark::State& state, bool full) {
  BevRenderer& renderer = bev_renderer(full);
  renderer.set_threads(static_cast<int>(state.range(0)));
  const std::vector<VehicleState>& states = garage().states;
  AutoExposure exposure(static_cast<int>(renderer.cameras().size()), garage().shader->params());
  BevImages out;
  uint64_t frame = 0;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    const VehicleState& s = states[frame % states.size()];
    renderer.render(std::vector<VehicleState>(renderer.cameras().size(), s), frame, &exposure,
                    &out);
    const std::string name =
        std::string(full ? "full" : "small") + "_t" + std::to_string(state.range(0)) + "_";
    dump(name + "bev", frame, out.bev);
    dump(name + "free", frame, out.flare_free);
    dump(name + "mask", frame, out.flare_mask);
    dump(name + "labels", frame, out.labels);
    ++frame;
  }
  report_frames(state, static_cast<int64_t>(frame), process_cpu_s() - cpu0);
}

void BM_BevFull(benchmark::State& state) { BM_Bev(state, true); }
void BM_BevSmall(benchmark::State& state) { BM_Bev(state, false); }

// One iteration: the four cameras' images of one frame.
void BM_Fisheye(benchmark::State& state) {
  FisheyeRenderer& renderer = fisheye_renderer(state.range(1) != 0);
  renderer.set_threads(static_cast<int>(state.range(0)));
  const std::vector<VehicleState>& states = garage().states;
  const int n_cam = static_cast<int>(renderer.cameras().size());
  AutoExposure exposure(n_cam, garage().shader->params());
  std::vector<cv::Mat> images(static_cast<size_t>(n_cam));
  uint64_t frame = 0;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    for (int c = 0; c < n_cam; ++c) {
      renderer.render(c, states[frame % states.size()], frame, &exposure, &images[c]);
      dump("fisheye" + std::to_string(state.range(1)) + "_t" + std::to_string(state.range(0)) +
               "_" + std::to_string(c),
           frame, images[c]);
    }
    ++frame;
  }
  report_frames(state, static_cast<int64_t>(frame), process_cpu_s() - cpu0);
}

void BM_Imu(benchmark::State& state) {
  const Trajectory& trajectory = *garage().trajectory;
  auto imu =
      std::make_unique<ImuSimulator>(trajectory, Eigen::Isometry3d::Identity(), ImuParams{}, 1);
  avm_imu_sample sample{};
  int64_t samples = 0;
  for (auto _ : state) {
    if (!imu->next(&sample)) {
      imu =
          std::make_unique<ImuSimulator>(trajectory, Eigen::Isometry3d::Identity(), ImuParams{}, 1);
      imu->next(&sample);
    }
    benchmark::DoNotOptimize(sample);
    ++samples;
  }
  state.counters["samples/s"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
}

void BM_Wheel(benchmark::State& state) {
  const Trajectory& trajectory = *garage().trajectory;
  auto wheels = std::make_unique<WheelSimulator>(trajectory, WheelGeometry{}, WheelParams{}, 1);
  avm_wheel_sample sample{};
  int64_t samples = 0;
  for (auto _ : state) {
    if (!wheels->next(&sample)) {
      wheels = std::make_unique<WheelSimulator>(trajectory, WheelGeometry{}, WheelParams{}, 1);
      wheels->next(&sample);
    }
    benchmark::DoNotOptimize(sample);
    ++samples;
  }
  state.counters["samples/s"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_WorldBuild)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_ShaderBuild)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_BevLookupBuild)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_BevFull)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_BevSmall)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_Fisheye)
    ->ArgNames({"threads", "full"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_Imu)->MeasureProcessCPUTime();
BENCHMARK(BM_Wheel)->MeasureProcessCPUTime();

}  // namespace
}  // namespace avm::sim

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  // Build the shared scene before timing and report what it is.
  const double cpu0 = avm::sim::process_cpu_s();
  const auto wall0 = std::chrono::steady_clock::now();
  const avm::sim::Garage& g = avm::sim::garage();
  const double setup_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const avm::sim::Shader& shader = *g.shader;
  char text[256];
  std::snprintf(text, sizeof text, "%.0f x %.0f m, %zu markings, %zu slots, %zu boxes, %zu lamps",
                g.world.length_m, g.world.width_m, g.world.markings.size(), g.world.slots.size(),
                g.world.boxes.size(), g.world.lamps.size());
  benchmark::AddCustomContext("garage", std::string("generate_world(WorldParams{}, 1): ") + text);
  std::snprintf(text, sizeof text, "plan_drive(DriveParams{}, 1): %.0f m, %.1f s; %d states",
                g.trajectory->path_length_m(), 1e-9 * static_cast<double>(g.trajectory->end_ns()),
                avm::sim::kStates);
  benchmark::AddCustomContext("drive", text);
  std::snprintf(text, sizeof text, "%.1f MiB, %zu level-0 tiles",
                static_cast<double>(shader.texture().memory_bytes()) / (1 << 20),
                shader.texture().tile_count(0));
  benchmark::AddCustomContext("floor_texture", text);
  std::snprintf(text, sizeof text, "%.2f s wall, %.2f s CPU; max RSS %.0f MiB", setup_s,
                avm::sim::process_cpu_s() - cpu0,
                static_cast<double>(avm::sim::max_rss_kib()) / 1024.0);
  benchmark::AddCustomContext("world+drive+shader build", text);
  benchmark::AddCustomContext("bev",
                              "full 1354x1632 from 1280x960 fisheyes; small 677x816 from "
                              "640x480 (sim_garage.yaml rig, kannala_brandt)");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
