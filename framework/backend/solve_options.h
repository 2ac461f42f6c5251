// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Options and report of a pose-graph solve (framework/backend/pose_graph.h). The defaults are
// the offline ones: single-threaded (deterministic, DESIGN.md §5) and tolerances of 1e-12, tight
// enough to reach the optimum to well within 1e-6 relative on the public benchmarks.
#ifndef AVM_FRAMEWORK_BACKEND_SOLVE_OPTIONS_H_
#define AVM_FRAMEWORK_BACKEND_SOLVE_OPTIONS_H_

#include <string>
#include <vector>

namespace avm::backend {

// What solve() minimizes.
enum class Objective {
  // g2o's χ² = Σ eᵀΩe with the full information matrices (the default).
  kChiSquare,
  // SE-Sync's F = Σ κ‖R_j − R_i R̃_ij‖_F² + τ‖t_j − t_i − R_i t̃_ij‖² (se_sync_objective.h), whose
  // optimum the SE-Sync paper publishes; used to compare with it like for like.
  kSeSync,
};

struct SolveOptions {
  Objective objective = Objective::kChiSquare;
  // Levenberg–Marquardt iterations at most [-].
  int max_iterations = 500;
  // Ceres' convergence tests: |Δcost| / cost [-], max‖gradient‖∞ after projection [-], and
  // ‖Δx‖ / (‖x‖ + tolerance) [-].
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-12;
  double parameter_tolerance = 1e-12;
  // Threads for Jacobian evaluation and the linear solver [-]. 1 is deterministic; more may
  // change the last bits of the result.
  int num_threads = 1;
  // Wall-clock limit [s]; 0 means none. A limited solve is not reproducible.
  double max_solver_time_s = 0.0;
  // Print Ceres' per-iteration progress to stderr.
  bool verbose = false;
};

// Every problem with `options`, one message each; empty when valid.
std::vector<std::string> validate_solve_options(const SolveOptions& options);

struct SolveReport {
  int iterations = 0;              // LM iterations, successful and unsuccessful [-]
  double initial_chi2 = 0.0;       // g2o χ² before the solve, without robust losses [-]
  double final_chi2 = 0.0;         // g2o χ² after the solve, without robust losses [-]
  double initial_objective = 0.0;  // what was minimized (χ² or F, robust losses applied) [-]
  double final_objective = 0.0;    // = 2 × Ceres' final cost [-]
  double time_s = 0.0;             // Ceres' total solve time [s]
  std::string termination;         // Ceres' termination type and message
  bool converged = false;          // Ceres stopped on a convergence test (not on a limit)
};

}  // namespace avm::backend

#endif  // AVM_FRAMEWORK_BACKEND_SOLVE_OPTIONS_H_
