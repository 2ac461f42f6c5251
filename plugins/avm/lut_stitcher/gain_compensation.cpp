// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/avm/lut_stitcher/gain_compensation.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <stdexcept>

namespace avm::stitch {

std::vector<std::string> validate_gain_options(const GainOptions& options) {
  std::vector<std::string> problems;
  if (!(options.noise_stddev > 0.0)) {
    problems.push_back("parameter 'gain_noise_stddev': must be > 0");
  }
  if (!(options.prior_stddev > 0.0)) {
    problems.push_back("parameter 'gain_prior_stddev': must be > 0");
  }
  if (!(options.smoothing >= 0.0 && options.smoothing < 1.0)) {
    problems.push_back("parameter 'gain_smoothing': must be in [0, 1)");
  }
  return problems;
}

std::vector<double> solve_gains(int cameras, const std::vector<BandOverlap>& overlaps,
                                const GainOptions& options) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(cameras, cameras);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(cameras);
  const double alpha = 1.0 / (options.noise_stddev * options.noise_stddev);
  const double beta = 1.0 / (options.prior_stddev * options.prior_stddev);
  for (const BandOverlap& o : overlaps) {
    if (o.a < 0 || o.b < 0 || o.a >= cameras || o.b >= cameras || o.a == o.b) {
      throw std::invalid_argument("gain compensation: bad camera pair");
    }
    if (o.count <= 0.0) {
      continue;
    }
    A(o.a, o.a) += o.count * (alpha * o.mean_a * o.mean_a + beta);
    A(o.b, o.b) += o.count * (alpha * o.mean_b * o.mean_b + beta);
    A(o.a, o.b) -= o.count * alpha * o.mean_a * o.mean_b;
    A(o.b, o.a) -= o.count * alpha * o.mean_a * o.mean_b;
    b(o.a) += o.count * beta;
    b(o.b) += o.count * beta;
  }
  for (int i = 0; i < cameras; ++i) {
    if (A(i, i) == 0.0) {  // in no band: keep 1
      A(i, i) = 1.0;
      b(i) = 1.0;
    }
  }
  const Eigen::VectorXd g = A.ldlt().solve(b);
  std::vector<double> gains(cameras, 1.0);
  for (int i = 0; i < cameras; ++i) {
    gains[i] = std::isfinite(g(i)) && g(i) > 0.0 ? g(i) : 1.0;
  }
  return gains;
}

}  // namespace avm::stitch
