// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The pose-graph core on the public benchmark graphs (tests/data/posegraph, docs/pose-graph.md):
// (1) from each file's vertices, the χ² minimum matches the independent scipy reference
//     (tests/reference/posegraph_reference_values.txt) within 1e-6 relative;
// (2) minimizing SE-Sync's F from the chordal start reaches the published F* within 0.05%.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "framework/backend/g2o_io.h"
#include "framework/backend/initialization.h"
#include "framework/backend/se_sync_objective.h"

namespace avm::backend {
namespace {

std::string data(const std::string& name) {
  return std::string(AVM_TEST_DATA_DIR "/posegraph/") + name + ".g2o";
}

std::map<std::string, std::string> reference_values() {
  std::ifstream in(AVM_SOURCE_DIR "/tests/reference/posegraph_reference_values.txt");
  std::map<std::string, std::string> values;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string key;
    std::string value;
    if (line.empty() || line[0] == '#' || !(fields >> key >> value)) {
      continue;
    }
    values[key] = value;
  }
  return values;
}

struct Solved {
  SolveReport report;
  double se_sync_f = 0.0;
};

Solved solve_file(const std::string& name, Initialization init, Objective objective) {
  G2oGraph g = read_g2o(data(name));
  SolveOptions options;
  options.objective = objective;
  Solved s;
  if (g.dimension == 3) {
    initialize(init, &g.graph_3d);
    s.report = g.graph_3d.solve(options);
    s.se_sync_f = se_sync_objective(g.graph_3d);
  } else {
    initialize(init, &g.graph_2d);
    s.report = g.graph_2d.solve(options);
    s.se_sync_f = se_sync_objective(g.graph_2d);
  }
  return s;
}

class ChiSquareReference : public ::testing::TestWithParam<const char*> {};

TEST_P(ChiSquareReference, MatchesTheScipyReference) {
  const std::string name = GetParam();
  const auto values = reference_values();
  ASSERT_TRUE(values.count(name + ".final_chi2")) << "no reference value for " << name;
  const double reference_initial = std::stod(values.at(name + ".initial_chi2"));
  const double reference_final = std::stod(values.at(name + ".final_chi2"));
  const Solved s = solve_file(name, Initialization::kVertices, Objective::kChiSquare);
  EXPECT_TRUE(s.report.converged) << s.report.termination;
  EXPECT_NEAR(s.report.initial_chi2, reference_initial, 1e-9 * reference_initial);
  EXPECT_NEAR(s.report.final_chi2, reference_final, 1e-6 * reference_final);
  RecordProperty("final_chi2", std::to_string(s.report.final_chi2));
  std::cout << name << ": chi2 " << s.report.initial_chi2 << " -> " << s.report.final_chi2
            << " (reference " << reference_final << "), " << s.report.iterations << " iterations, "
            << s.report.time_s << " s\n";
}

INSTANTIATE_TEST_SUITE_P(PublicGraphs, ChiSquareReference,
                         ::testing::Values("intel", "MIT", "smallGrid3D", "sphere2500"));

struct Published {
  const char* name;
  double f_star;  // Rosen et al., IJRR 2019, Tables 1–2
  friend void PrintTo(const Published& p, std::ostream* out) { *out << p.name; }
};

class SeSyncOptimum : public ::testing::TestWithParam<Published> {};

TEST_P(SeSyncOptimum, ReachesPublishedOptimumFromChordal) {
  const Published p = GetParam();
  const Solved s = solve_file(p.name, Initialization::kChordal, Objective::kSeSync);
  EXPECT_TRUE(s.report.converged) << s.report.termination;
  EXPECT_NEAR(s.report.final_objective, s.se_sync_f, 1e-9 * s.se_sync_f);
  EXPECT_NEAR(s.se_sync_f, p.f_star, 5e-4 * p.f_star) << p.name;
  std::cout << p.name << ": F " << s.se_sync_f << " vs F* " << p.f_star << " ("
            << 100.0 * (s.se_sync_f - p.f_star) / p.f_star << " %), " << s.report.time_s << " s\n";
}

INSTANTIATE_TEST_SUITE_P(PublicGraphs, SeSyncOptimum,
                         ::testing::Values(Published{"intel", 52.35}, Published{"CSAIL", 31.70},
                                           Published{"manhattan", 6432.0},
                                           Published{"sphere2500", 1687.0}),
                         [](const auto& test) { return std::string(test.param.name); });

// The edge-only files from the plain odometry chain: χ² reaches the same minimum as from the
// chordal start (reported in docs/pose-graph.md).
TEST(OdometryStart, EdgeOnlyFilesReachTheChordalMinimum) {
  for (const char* name : {"CSAIL", "manhattan"}) {
    const Solved odometry = solve_file(name, Initialization::kOdometry, Objective::kChiSquare);
    const Solved chordal = solve_file(name, Initialization::kChordal, Objective::kChiSquare);
    std::cout << name << ": chi2 from odometry " << odometry.report.final_chi2 << ", from chordal "
              << chordal.report.final_chi2 << "\n";
    EXPECT_NEAR(odometry.report.final_chi2, chordal.report.final_chi2,
                1e-6 * chordal.report.final_chi2)
        << name;
  }
}

}  // namespace
}  // namespace avm::backend
