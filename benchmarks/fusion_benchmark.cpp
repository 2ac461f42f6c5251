// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The fusion modes' cost on one core (plugins/fusion/core, called directly): the garage
// simulator's IMU (200 Hz) and wheel (50 Hz) samples of the first 60 s of the test garage's
// default drive (make_drive_test_world(), plan_drive(DriveParams{}, 7), noise seed 1) are made
// once; then per mode (wheel, imu, imu_wheel, default options):
//   BM_Stream      all 15 000 samples into a fresh instance (items/s = samples/s)
//   BM_Predict     predict() 50 ms behind the newest sample (checkpoint + replay) after them
//   BM_Preintegrate preintegrate() over the last 1 s (a keyframe gap)
// The configuration is printed first.
//
//   cmake --build build/release --target avm_fusion_benchmark
//   taskset -c 0 build/release/benchmarks/avm_fusion_benchmark
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <variant>
#include <vector>

#include "plugins/fusion/core/imu_mode.h"
#include "plugins/fusion/core/imu_wheel_mode.h"
#include "plugins/fusion/core/wheel_mode.h"
#include "plugins/sources/garage_sim/sim/route_planner.h"
#include "tests/plugins/fusion/modes/fusion_sim_support.h"
#include "tests/plugins/sources/garage_sim/drive_test_world.h"

namespace {

using Sample = std::variant<avm_imu_sample, avm_wheel_sample>;
constexpr int64_t kEndNs = 60'000'000'000;

const std::vector<Sample>& samples() {
  static const std::vector<Sample> cache = [] {
    const avm::sim::World world = avm::sim::testing::make_drive_test_world();
    const auto drive = avm::sim::plan_drive(world, avm::sim::DriveParams{}, 7);
    std::vector<Sample> out;
    avm::fusion::testing::stream_drive(
        *drive, avm::sim::ImuParams{}, avm::sim::WheelParams{}, 1, kEndNs,
        [&](const avm_imu_sample& s) { out.emplace_back(s); },
        [&](const avm_wheel_sample& s) { out.emplace_back(s); });
    std::printf(
        "fusion benchmark: %zu samples over %.0f s (IMU 200 Hz, wheels 50 Hz), default "
        "FusionOptions (history_s %.0f), one thread\n",
        out.size(), 1e-9 * static_cast<double>(kEndNs), avm::fusion::FusionOptions{}.history_s);
    return out;
  }();
  return cache;
}

std::unique_ptr<avm::fusion::FusionEstimator> make(int mode, const avm::sdk::Rig& rig) {
  const avm::fusion::FusionOptions o;
  switch (mode) {
    case 0:
      return std::make_unique<avm::fusion::WheelMode>(o, &rig);
    case 1:
      return std::make_unique<avm::fusion::ImuMode>(o, &rig);
    default:
      return std::make_unique<avm::fusion::ImuWheelMode>(o, &rig);
  }
}

void feed(avm::fusion::FusionEstimator* m) {
  for (const Sample& s : samples()) {
    if (const auto* i = std::get_if<avm_imu_sample>(&s)) {
      m->add_imu(*i);
    } else {
      m->add_wheels(std::get<avm_wheel_sample>(s));
    }
  }
}

const char* kNames[3] = {"wheel", "imu", "imu_wheel"};

void BM_Stream(benchmark::State& state) {
  const avm::sdk::Rig rig = avm::fusion::testing::sim_rig();
  samples();
  for (auto _ : state) {
    auto m = make(static_cast<int>(state.range(0)), rig);
    feed(m.get());
    benchmark::DoNotOptimize(m->state());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(samples().size()));
  state.SetLabel(kNames[state.range(0)]);
}

void BM_Predict(benchmark::State& state) {
  const avm::sdk::Rig rig = avm::fusion::testing::sim_rig();
  auto m = make(static_cast<int>(state.range(0)), rig);
  feed(m.get());
  for (auto _ : state) {
    benchmark::DoNotOptimize(m->predict(kEndNs - 50'000'000));
  }
  state.SetLabel(kNames[state.range(0)]);
}

void BM_Preintegrate(benchmark::State& state) {
  const avm::sdk::Rig rig = avm::fusion::testing::sim_rig();
  auto m = make(static_cast<int>(state.range(0)), rig);
  feed(m.get());
  for (auto _ : state) {
    benchmark::DoNotOptimize(m->preintegrate(kEndNs - 1'000'000'000, kEndNs));
  }
  state.SetLabel(kNames[state.range(0)]);
}

BENCHMARK(BM_Stream)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Predict)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Preintegrate)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
