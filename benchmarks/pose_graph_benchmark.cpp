// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Solve time of the pose-graph core on the public benchmark graphs (tests/data/posegraph), at 1
// and 2 Ceres threads. Files with vertices start from them; CSAIL and manhattan (edges only)
// from the chordal initialization, which is done once outside the timed region. The time is
// Ceres' own solve time (manual time); the counters give iterations and final χ².
#include <benchmark/benchmark.h>

#include <iostream>
#include <string>
#include <thread>

#include "framework/backend/g2o_io.h"
#include "framework/backend/initialization.h"

namespace {

using avm::backend::G2oGraph;
using avm::backend::SolveOptions;
using avm::backend::SolveReport;

const char* const kFiles[] = {"intel", "MIT", "CSAIL", "manhattan", "smallGrid3D", "sphere2500"};

G2oGraph load(const std::string& name) {
  G2oGraph g = avm::backend::read_g2o(std::string(AVM_POSEGRAPH_DATA_DIR "/") + name + ".g2o");
  if (!g.has_vertices) {
    if (g.dimension == 3) {
      avm::backend::initialize_chordal(&g.graph_3d);
    } else {
      avm::backend::initialize_chordal(&g.graph_2d);
    }
  }
  return g;
}

void solve_file(benchmark::State& state, const std::string& name) {
  const G2oGraph start = load(name);
  SolveOptions options;
  options.num_threads = static_cast<int>(state.range(0));
  SolveReport report;
  for (auto _ : state) {
    G2oGraph g = start;
    report = g.dimension == 3 ? g.graph_3d.solve(options) : g.graph_2d.solve(options);
    state.SetIterationTime(report.time_s);
  }
  state.counters["iterations"] = report.iterations;
  state.counters["final_chi2"] = report.final_chi2;
}

}  // namespace

int main(int argc, char** argv) {
  const SolveOptions defaults;
  std::cout << "avm_pose_graph_benchmark: Ceres Levenberg-Marquardt, SPARSE_NORMAL_CHOLESKY, "
            << "chi-square objective, tolerances (function, gradient, parameter) "
            << defaults.function_tolerance << ", " << defaults.gradient_tolerance << ", "
            << defaults.parameter_tolerance << ", max " << defaults.max_iterations
            << " iterations; threads 1 and 2; hardware threads "
            << std::thread::hardware_concurrency() << "\n"
            << "data: " << AVM_POSEGRAPH_DATA_DIR
            << " (vertices as start; CSAIL, manhattan from the chordal initialization)\n";
  for (const char* name : kFiles) {
    benchmark::RegisterBenchmark((std::string("solve/") + name).c_str(),
                                 [name](benchmark::State& s) { solve_file(s, name); })
        ->Arg(1)
        ->Arg(2)
        ->ArgName("threads")
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
