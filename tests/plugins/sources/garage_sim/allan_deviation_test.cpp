// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The IMU acceptance test: the overlapping Allan deviation of 10 h of simulated static
// IMU data (7.2 M samples at 200 Hz, default consumer-MEMS parameters, seed 3) recovers the
// configured white-noise density and bias random walk within 10% on every axis.
//
// Overlapping Allan variance from the cumulative sum θ_k = Σ x·τ0 (octave-spaced τ = m·τ0):
//   σ²(τ) = Σ_k (θ_{k+2m} − 2θ_{k+m} + θ_k)² / (2τ²(N − 2m)).
// The two terms are read as the issue names them: N from the −½ slope, K from the +½ slope
// σ(τ) = K·√(τ/3). Because the accelerometer's random walk already lifts σ(1 s) by ~40% at
// these parameters, both come from one weighted least-squares fit of σ²(τ) = N²/τ + K²τ/3 over
// τ ∈ [0.02 s, T/8] (weights 1/σ⁴: relative errors); for the gyroscope σ(τ = 1 s) itself is
// also checked against N (its random walk adds 0.1% there).
// Run: build/h2/tests/garage_sim_allan_deviation_test  (about 4 s in Release on this machine)
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "plugins/sources/garage_sim/sim/imu_simulator.h"
#include "tests/plugins/sources/garage_sim/static_trajectory.h"

namespace avm::sim {
namespace {

struct AllanPoint {
  double tau, sigma;
};

std::vector<AllanPoint> overlapping_adev(const std::vector<float>& x, double tau0) {
  std::vector<double> theta(x.size() + 1, 0.0);
  for (size_t i = 0; i < x.size(); ++i) {
    theta[i + 1] = theta[i] + static_cast<double>(x[i]) * tau0;
  }
  const size_t n = theta.size();
  std::vector<AllanPoint> out;
  for (size_t m = 1; 2 * m < n / 4; m *= 2) {
    double sum = 0.0;
    for (size_t k = 0; k + 2 * m < n; ++k) {
      const double d = theta[k + 2 * m] - 2.0 * theta[k + m] + theta[k];
      sum += d * d;
    }
    const double tau = static_cast<double>(m) * tau0;
    out.push_back({tau, std::sqrt(sum / (2.0 * tau * tau * static_cast<double>(n - 2 * m)))});
  }
  return out;
}

// Weighted least squares of σ² = a/τ + b·τ; returns (N, K) = (√a, √(3b)).
std::pair<double, double> fit_white_and_walk(const std::vector<AllanPoint>& adev, double tau_max) {
  double s11 = 0, s12 = 0, s22 = 0, r1 = 0, r2 = 0;
  for (const AllanPoint& p : adev) {
    if (p.tau < 0.02 || p.tau > tau_max) {
      continue;
    }
    const double y = p.sigma * p.sigma, w = 1.0 / (y * y);
    const double f1 = 1.0 / p.tau, f2 = p.tau;
    s11 += w * f1 * f1;
    s12 += w * f1 * f2;
    s22 += w * f2 * f2;
    r1 += w * f1 * y;
    r2 += w * f2 * y;
  }
  const double det = s11 * s22 - s12 * s12;
  const double a = (r1 * s22 - r2 * s12) / det, b = (s11 * r2 - s12 * r1) / det;
  return {std::sqrt(a), std::sqrt(3.0 * b)};
}

TEST(AllanDeviation, TenHoursStaticRecoverNoiseDensityAndRandomWalk) {
  const double hours = 10.0;
  const testing::StaticTrajectory still(static_cast<int64_t>(hours * 3600e9), 0.0, 0.0, 0.3);
  Eigen::Isometry3d T_base_imu = Eigen::Isometry3d::Identity();
  T_base_imu.linear() =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T_base_imu.translation() = Eigen::Vector3d(1.4, 0.0, 0.5);
  const ImuParams params;
  ImuSimulator imu(still, T_base_imu, params, 3);
  const avm_imu_sample truth = ideal_imu_sample(still.state_at(0), T_base_imu, params.gravity);
  const size_t n = static_cast<size_t>(imu.sample_count());
  ASSERT_GE(n, 7'200'000u);
  std::vector<std::vector<float>> axes(6, std::vector<float>(n));
  avm_imu_sample s;
  for (size_t k = 0; k < n; ++k) {
    ASSERT_TRUE(imu.next(&s));
    for (int i = 0; i < 3; ++i) {
      axes[i][k] = static_cast<float>(s.gyro[i] - truth.gyro[i]);
      axes[3 + i][k] = static_cast<float>(s.accel[i] - truth.accel[i]);
    }
  }
  const double tau0 = 1.0 / params.rate_hz;
  for (int i = 0; i < 6; ++i) {
    const bool gyro = i < 3;
    const double n_true =
        gyro ? params.gyroscope_noise_density : params.accelerometer_noise_density;
    const double k_true = gyro ? params.gyroscope_random_walk : params.accelerometer_random_walk;
    const std::vector<AllanPoint> adev = overlapping_adev(axes[i], tau0);
    axes[i].clear();
    axes[i].shrink_to_fit();
    const auto [n_fit, k_fit] = fit_white_and_walk(adev, hours * 3600.0 / 8.0);
    double sigma_1s = 0.0;
    for (const AllanPoint& p : adev) {
      sigma_1s = std::abs(p.tau - 1.28) < 1e-9 ? p.sigma / std::sqrt(1.0 / 1.28) : sigma_1s;
    }
    std::cout << (gyro ? "gyro" : "accel") << " axis " << i % 3 << ": N " << n_fit << " ("
              << n_fit / n_true - 1.0 << "), K " << k_fit << " (" << k_fit / k_true - 1.0
              << "), σ(1.28 s)·√1.28 " << sigma_1s << "\n";
    EXPECT_NEAR(n_fit / n_true, 1.0, 0.10) << "axis " << i;
    EXPECT_NEAR(k_fit / k_true, 1.0, 0.10) << "axis " << i;
    if (gyro) {
      EXPECT_NEAR(sigma_1s / n_true, 1.0, 0.10) << "axis " << i;
    }
  }
}

}  // namespace
}  // namespace avm::sim
