// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The Ceres side shared by PoseGraph2d and PoseGraph3d: robust losses and one solver setup,
// so both graphs stop on the same tests and report the same way. Internal to avm_backend.
#ifndef AVM_FRAMEWORK_BACKEND_CERES_SOLVE_H_
#define AVM_FRAMEWORK_BACKEND_CERES_SOLVE_H_

#include <ceres/loss_function.h>
#include <ceres/problem.h>

#include "framework/backend/pose_graph.h"
#include "framework/backend/solve_options.h"

namespace avm::backend {

// A new Ceres loss for `loss` (owned by the problem it is added to), nullptr for kNone.
ceres::LossFunction* make_loss_function(const RobustLoss& loss);

// Throws std::invalid_argument listing every problem with `options`.
void check_solve_options(const SolveOptions& options);

// Solves `problem` (Levenberg–Marquardt, sparse normal Cholesky) and fills the iteration count,
// objectives (2 × Ceres' costs), time, termination and converged fields of the report.
SolveReport solve_problem(const SolveOptions& options, ceres::Problem* problem);

}  // namespace avm::backend

#endif  // AVM_FRAMEWORK_BACKEND_CERES_SOLVE_H_
