// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/backend/ceres_solve.h"

#include <ceres/solver.h>

#include <stdexcept>

namespace avm::backend {

ceres::LossFunction* make_loss_function(const RobustLoss& loss) {
  switch (loss.type) {
    case RobustLossType::kHuber:
      return new ceres::HuberLoss(loss.scale);
    case RobustLossType::kCauchy:
      return new ceres::CauchyLoss(loss.scale);
    case RobustLossType::kNone:
      break;
  }
  return nullptr;
}

void check_solve_options(const SolveOptions& options) {
  const std::vector<std::string> problems = validate_solve_options(options);
  if (problems.empty()) {
    return;
  }
  std::string message = "invalid solve options:";
  for (const auto& p : problems) {
    message += " " + p + ";";
  }
  message.pop_back();
  throw std::invalid_argument(message);
}

SolveReport solve_problem(const SolveOptions& options, ceres::Problem* problem) {
  ceres::Solver::Options solver;
  solver.minimizer_type = ceres::TRUST_REGION;
  solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = options.function_tolerance;
  solver.gradient_tolerance = options.gradient_tolerance;
  solver.parameter_tolerance = options.parameter_tolerance;
  solver.num_threads = options.num_threads;
  if (options.max_solver_time_s > 0.0) {
    solver.max_solver_time_in_seconds = options.max_solver_time_s;
  }
  solver.minimizer_progress_to_stdout = options.verbose;
  solver.logging_type = options.verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;

  ceres::Solver::Summary summary;
  ceres::Solve(solver, problem, &summary);

  SolveReport report;
  report.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  report.initial_objective = 2.0 * summary.initial_cost;
  report.final_objective = 2.0 * summary.final_cost;
  report.time_s = summary.total_time_in_seconds;
  report.termination = std::string(ceres::TerminationTypeToString(summary.termination_type)) +
                       ": " + summary.message;
  report.converged = summary.termination_type == ceres::CONVERGENCE;
  if (summary.termination_type == ceres::FAILURE) {
    report.converged = false;
  }
  return report;
}

}  // namespace avm::backend
