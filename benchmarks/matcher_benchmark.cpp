// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Semantic ICP per frame (plugins/matchers/core/semantic_icp.h), both variants, at the sizes the
// pipeline sees: a source of 1-3 k points per BEV frame after extraction against a target local
// map of ~10 keyframes, 10-30 k points. Scenes are the tests' synthetic garage aisle
// (tests/plugins/matchers/core/semantic_scene.h: 0.15 m stripes, σ 0.02 m, 10 % outliers),
// guesses off by up to 0.3 m and 3°. Single-threaded (the matcher uses one core); each case is
// repeated 5 times and reported as mean / median / stddev.
//   BM_MatchTarget/<variant>/<source points>/<target points>: one match_target (association,
//     Gauss-Newton, covariance, score), the target built once outside the timed loop;
//   BM_SetTarget/<variant>/<target points>: copying the target, its per-class KD-trees and
//     local lines (once per new local map, i.e. per keyframe).
// Command (Release): build/<dir>/benchmarks/avm_matcher_benchmark
//   (pin to one core with `taskset -c 0` where the machine is shared).
// Measured when it landed (taskset -c 0 on a shared 2-core machine, load ~7, so CPU time is the
// figure; medians of 5): match_target icp_line 2.8-5.5 ms (1 k source), 4.8-7.1 ms (2 k),
// 5.7-9.8 ms (3 k) over 10-30 k targets, 6-8 iterations; icp_point 4.8-9.1 / 11-19 / 21-31 ms,
// 23-50 iterations. set_target 6.2 / 16 / 29 ms for 10 / 20 / 30 k points (both variants).
#include <benchmark/benchmark.h>

#include <iostream>
#include <string>
#include <vector>

#include "plugins/matchers/core/semantic_icp.h"
#include "tests/plugins/matchers/core/semantic_scene.h"

namespace {

using avm::matchers::IcpVariant;
using avm::matchers::Pose2;
namespace scene = avm::matchers::testing;

const std::vector<scene::Stroke>& aisle() {
  static const std::vector<scene::Stroke> strokes = scene::garage_scene(20.0);
  return strokes;
}

double total_length() {
  double length = 0.0;
  for (const scene::Stroke& s : aisle()) {
    length += (s.b - s.a).norm();
  }
  return length;
}

// A target of about `points` points over the whole aisle.
std::vector<avm_point> target_of(int points) {
  return scene::sample(aisle(), {points / total_length(), 0.02}, 100, 0);
}

// A BEV frame of about `points` points (the window sees ~40 % of the aisle's paint).
std::vector<avm_point> source_of(int points, const Pose2& T_world_base) {
  const double in_window =
      static_cast<double>(scene::frame(aisle(), {100.0, 0.0}, T_world_base, 1).size() / 100.0);
  return scene::frame(aisle(), {points / 1.1 / in_window, 0.02}, T_world_base, 200, 0.10);
}

void BM_MatchTarget(benchmark::State& state, IcpVariant variant) {
  avm::matchers::SemanticIcp icp(avm::matchers::defaults_for(variant));
  const std::vector<avm_point> target = target_of(static_cast<int>(state.range(1)));
  icp.set_target(target.data(), target.size());
  const Pose2 truth{1.5, 0.4, 0.3};
  const Pose2 guess{1.75, 0.2, 0.3 + 0.05};
  const std::vector<avm_point> source = source_of(static_cast<int>(state.range(0)), truth);
  avm::matchers::IcpResult result;
  for (auto _ : state) {
    result = icp.match(source.data(), source.size(), guess);
    benchmark::DoNotOptimize(result);
  }
  state.counters["source_points"] = static_cast<double>(source.size());
  state.counters["target_points"] = static_cast<double>(target.size());
  state.counters["iterations"] = result.iterations;
  state.counters["converged"] = result.converged ? 1 : 0;
  state.counters["error_m"] = result.T_target_source.local(truth).head<2>().norm();
}

void BM_SetTarget(benchmark::State& state, IcpVariant variant) {
  avm::matchers::SemanticIcp icp(avm::matchers::defaults_for(variant));
  const std::vector<avm_point> target = target_of(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    icp.set_target(target.data(), target.size());
  }
  state.counters["target_points"] = static_cast<double>(target.size());
}

void match_sizes(benchmark::internal::Benchmark* b) {
  for (int source : {1000, 2000, 3000}) {
    for (int target : {10000, 20000, 30000}) {
      b->Args({source, target});
    }
  }
  b->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
}

void target_sizes(benchmark::internal::Benchmark* b) {
  b->Arg(10000)->Arg(20000)->Arg(30000);
  b->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
}

BENCHMARK_CAPTURE(BM_MatchTarget, icp_point, IcpVariant::kPointToPoint)->Apply(match_sizes);
BENCHMARK_CAPTURE(BM_MatchTarget, icp_line, IcpVariant::kPointToLine)->Apply(match_sizes);
BENCHMARK_CAPTURE(BM_SetTarget, icp_point, IcpVariant::kPointToPoint)->Apply(target_sizes);
BENCHMARK_CAPTURE(BM_SetTarget, icp_line, IcpVariant::kPointToLine)->Apply(target_sizes);

}  // namespace

int main(int argc, char** argv) {
  for (IcpVariant v : {IcpVariant::kPointToPoint, IcpVariant::kPointToLine}) {
    const avm::matchers::IcpOptions o = avm::matchers::defaults_for(v);
    std::cout << "avm_matcher_benchmark: "
              << (v == IcpVariant::kPointToPoint ? "icp_point" : "icp_line")
              << " defaults: max_iterations " << o.max_iterations << ", gate "
              << o.max_correspondence_distance_m << " -> " << o.min_correspondence_distance_m
              << " m x" << o.correspondence_distance_decay << "/iteration, tolerances "
              << o.translation_tolerance_m << " m / " << o.rotation_tolerance_rad << " rad, huber "
              << o.robust_scale_m << " m, line radius " << o.line_radius_m << " m, overlap radius "
              << o.overlap_radius_m << " m\n";
  }
  std::cout << "scene: synthetic garage aisle 40 m, 0.15 m stripes, noise 0.02 m, 10 % source "
               "outliers; guess off by (0.25, -0.2) m, 0.05 rad; single thread\n";
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
