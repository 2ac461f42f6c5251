// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/app/optimize_command.h"

#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "framework/app/exit_codes.h"
#include "framework/backend/g2o_io.h"
#include "framework/backend/initialization.h"
#include "framework/backend/se_sync_objective.h"

namespace avm::app {
namespace {

using nlohmann::json;

struct Figures {
  backend::InitializationReport init;
  double chi2_after_init = 0.0;
  backend::SolveReport solve;
  double se_sync_f = 0.0;
};

template <typename Graph>
Figures optimize(backend::Initialization initialization, const backend::SolveOptions& solve,
                 Graph* graph) {
  Figures f;
  f.init = backend::initialize(initialization, graph);
  f.chi2_after_init = graph->chi2();
  f.solve = graph->solve(solve);
  f.se_sync_f = backend::se_sync_objective(*graph);
  return f;
}

std::string number(double v) {
  std::ostringstream s;
  s << std::setprecision(12) << v;
  return s.str();
}

}  // namespace

void add_optimize_command(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<OptimizeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "optimize",
      "Optimize a g2o pose graph (VERTEX_SE2/EDGE_SE2 or VERTEX_SE3:QUAT/EDGE_SE3:QUAT) with the "
      "pose-graph core and print iterations, chi-square before and after, SE-Sync's F, time and "
      "the termination reason.");
  cmd->add_option("file", options->input, "The g2o file")->required();
  cmd->add_option("--init", options->init,
                  "Initial estimate: 'vertices' (the file's own; the default when it has any), "
                  "'odometry' (compose edges along the odometry chain from the fixed node), or "
                  "'chordal' (chordal relaxation of the rotations, then linear translations; the "
                  "default for files with edges only, e.g. CSAIL, manhattan)")
      ->check(CLI::IsMember({"vertices", "odometry", "chordal"}));
  cmd->add_option("--objective", options->objective,
                  "What to minimize: 'chi2' (g2o's chi-square, default) or 'se-sync' (SE-Sync's "
                  "F, to compare with its published optima)")
      ->check(CLI::IsMember({"chi2", "se-sync"}));
  cmd->add_option("--out", options->out,
                  "Write the optimized graph here as g2o (17 significant digits; the input's "
                  "edges, its FIX lines, the optimized vertices)");
  cmd->add_option("--threads", options->threads,
                  "Ceres threads; 1 (default) is deterministic, more may change the last digits")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--max-iterations", options->max_iterations,
                  "Levenberg-Marquardt iterations at most (default 500)")
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--tolerance", options->tolerance,
                  "Ceres' function, gradient and parameter tolerance (default 1e-12)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--json", options->json, "Print one JSON object instead of text");
  cmd->add_flag("--verbose", options->verbose, "Print Ceres' per-iteration progress");
  cmd->footer(
      "Chi-square is g2o's: chi2 = sum over edges of e^T Omega e, with e = t2v(Z^-1 (Xi^-1 Xj)) "
      "(SE(2): x, y and the angle wrapped to (-pi, pi]; SE(3): translation and the quaternion's "
      "x, y, z with w >= 0) and Omega the edge's information matrix, read upper-triangular row "
      "by row. Ceres minimizes 1/2 sum |r|^2, so chi2 = 2 x its cost.\n"
      "F is SE-Sync's objective sum kappa |Rj - Ri Rij|_F^2 + tau |tj - ti - Ri tij|^2 "
      "(docs/pose-graph.md gives kappa and tau).\n"
      "The node with the smallest id is held fixed unless the file has FIX lines.\n"
      "Exit codes: 0 solved (the termination reason is printed; a solve stopped by the "
      "iteration limit is still 0), 1 the solver failed or --out cannot be written, 2 usage "
      "error or a malformed g2o file (the message names FILE:LINE).");
  cmd->callback([options, exit_code] { *exit_code = run_optimize_command(*options); });
}

int run_optimize_command(const OptimizeOptions& options) {
  backend::G2oGraph g2o;
  try {
    g2o = backend::read_g2o(options.input);
  } catch (const backend::G2oError& e) {
    std::cerr << "avm-slam optimize: " << e.what() << "\n";
    return kUsage;
  }
  for (const auto& w : g2o.warnings) {
    std::cerr << "warning: " << w << "\n";
  }
  if (g2o.dimension == 0) {
    std::cerr << "avm-slam optimize: " << options.input << ": no vertices or edges\n";
    return kUsage;
  }
  const backend::Initialization initialization =
      options.init.empty() ? (g2o.has_vertices ? backend::Initialization::kVertices
                                               : backend::Initialization::kChordal)
                           : backend::parse_initialization(options.init);
  backend::SolveOptions solve;
  solve.objective =
      options.objective == "se-sync" ? backend::Objective::kSeSync : backend::Objective::kChiSquare;
  solve.num_threads = options.threads;
  solve.max_iterations = options.max_iterations;
  solve.function_tolerance = solve.gradient_tolerance = solve.parameter_tolerance =
      options.tolerance;
  solve.verbose = options.verbose;

  Figures f;
  std::size_t nodes = 0;
  std::size_t edges = 0;
  try {
    if (g2o.dimension == 3) {
      f = optimize(initialization, solve, &g2o.graph_3d);
      nodes = g2o.graph_3d.nodes().size();
      edges = g2o.graph_3d.edges().size();
    } else {
      f = optimize(initialization, solve, &g2o.graph_2d);
      nodes = g2o.graph_2d.nodes().size();
      edges = g2o.graph_2d.edges().size();
    }
  } catch (const std::exception& e) {
    std::cerr << "avm-slam optimize: " << options.input << ": " << e.what() << "\n";
    return kRuntimeFailure;
  }
  const bool failed = f.solve.termination.rfind("FAILURE", 0) == 0;
  if (options.json) {
    std::cout << json{{"file", options.input},
                      {"dimension", g2o.dimension},
                      {"nodes", nodes},
                      {"edges", edges},
                      {"init", backend::initialization_name(initialization)},
                      {"objective", options.objective},
                      {"threads", options.threads},
                      {"unreached_nodes", f.init.unreached},
                      {"iterations", f.solve.iterations},
                      {"initial_chi2", f.solve.initial_chi2},
                      {"final_chi2", f.solve.final_chi2},
                      {"initial_objective", f.solve.initial_objective},
                      {"final_objective", f.solve.final_objective},
                      {"se_sync_f", f.se_sync_f},
                      {"time_s", f.solve.time_s},
                      {"termination", f.solve.termination},
                      {"converged", f.solve.converged}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << options.input << ": SE(" << g2o.dimension << "), " << nodes << " nodes, " << edges
              << " edges\n"
              << "  init:         " << backend::initialization_name(initialization);
    if (initialization != backend::Initialization::kVertices) {
      std::cout << " (" << f.init.initialized << " nodes set, " << f.init.unreached
                << " unreached)";
    }
    std::cout << "\n  objective:    " << options.objective << ", " << options.threads
              << " thread(s)\n"
              << "  iterations:   " << f.solve.iterations << "\n"
              << "  initial chi2: " << number(f.solve.initial_chi2) << "\n"
              << "  final chi2:   " << number(f.solve.final_chi2) << "\n"
              << "  SE-Sync F:    " << number(f.se_sync_f) << "\n"
              << "  time:         " << number(f.solve.time_s) << " s\n"
              << "  termination:  " << f.solve.termination << "\n";
  }
  if (f.init.unreached > 0) {
    std::cerr << "warning: " << f.init.unreached
              << " node(s) are not connected to the fixed node and were left as read\n";
  }
  if (!options.out.empty()) {
    try {
      backend::write_g2o_file(g2o, options.out);
    } catch (const backend::G2oError& e) {
      std::cerr << "avm-slam optimize: " << e.what() << "\n";
      return kRuntimeFailure;
    }
  }
  return failed ? kRuntimeFailure : kSuccess;
}

}  // namespace avm::app
