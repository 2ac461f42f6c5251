// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/backend/solve_options.h"

#include <cmath>

namespace avm::backend {

std::vector<std::string> validate_solve_options(const SolveOptions& options) {
  std::vector<std::string> problems;
  if (options.max_iterations < 0) {
    problems.push_back("max_iterations must be >= 0 (is " + std::to_string(options.max_iterations) +
                       ")");
  }
  const struct {
    const char* name;
    double value;
  } tolerances[] = {{"function_tolerance", options.function_tolerance},
                    {"gradient_tolerance", options.gradient_tolerance},
                    {"parameter_tolerance", options.parameter_tolerance}};
  for (const auto& t : tolerances) {
    if (!(t.value >= 0.0) || !std::isfinite(t.value)) {
      problems.push_back(std::string(t.name) + " must be a finite value >= 0");
    }
  }
  if (options.num_threads < 1) {
    problems.push_back("num_threads must be >= 1 (is " + std::to_string(options.num_threads) + ")");
  }
  if (!(options.max_solver_time_s >= 0.0)) {
    problems.push_back("max_solver_time_s must be >= 0 (0 means no limit)");
  }
  return problems;
}

}  // namespace avm::backend
