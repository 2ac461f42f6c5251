// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Gyroscope pre-integration of the rotation ΔR = R_start_current of base_link (Forster et al.,
// "On-Manifold Preintegration for Real-Time Visual-Inertial Odometry", T-RO 2017, §V-A):
//   ΔR' = ΔR·Exp((ω̄ − b̂)·Δt),   ω̄ the interval's mean rate (trapezoidal: the two samples'
//        mean; one held rate when extrapolating), in base_link (ω_base = R_base_imu·ω_imu).
// Errors: ΔR_true = ΔR·Exp(δφ) (right perturbation), δb = b_true − b̂ (the bias error), and
//   δφ' = Exp(φ)ᵀ·δφ − J_r(φ)·Δt·(δb + η),  δb' = δb + ζ,                        (Forster Eq. 59)
//   ∂δφ/∂b' = Exp(φ)ᵀ·∂δφ/∂b − J_r(φ)·Δt                                          (Forster Eq. 44)
// with η the gyro white noise held over the interval, Var η = σ_g²/Δt_s per axis (Kalibr
// density σ_g [rad/s/√Hz] → discrete variance σ_g²·f_s for samples at f_s = 1/Δt_s), so a full
// interval adds σ_g²·Δt to δφ; ζ the bias random walk, Var ζ = σ_bw²·Δt (σ_bw [rad/s²/√Hz]).
// The 6×6 covariance of (δφ, δb) starts at diag(0, P_b): the bias uncertainty at the start is
// carried through, so the rotation covariance includes it (marginalized); dR_dbias is the
// Jacobian a consumer that estimates the bias uses to correct ΔR (then it should subtract
// dR_dbias·P_b·dR_dbiasᵀ, documented in the modes).
#ifndef AVM_PLUGINS_FUSION_CORE_GYRO_PREINTEGRATION_H_
#define AVM_PLUGINS_FUSION_CORE_GYRO_PREINTEGRATION_H_

#include <Eigen/Core>

namespace avm::fusion {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

Eigen::Matrix3d so3_exp(const Eigen::Vector3d& phi);
Eigen::Vector3d so3_log(const Eigen::Matrix3d& R);
Eigen::Matrix3d so3_right_jacobian(const Eigen::Vector3d& phi);

class GyroIntegrator {
 public:
  GyroIntegrator() = default;
  // noise_density σ_g [rad/s/√Hz], random_walk σ_bw [rad/s²/√Hz].
  GyroIntegrator(double noise_density, double random_walk)
      : noise_density_(noise_density), random_walk_(random_walk) {}
  // ΔR = I; covariance diag(0, bias_covariance); Jacobian 0.
  void reset(const Eigen::Matrix3d& bias_covariance);
  // A new bias estimate, independent of the old one's error: the bias block becomes
  // `bias_covariance`, its correlation with δφ is dropped.
  void reset_bias(const Eigen::Matrix3d& bias_covariance);
  // Integrates the bias-corrected mean rate ω̄ − b̂ [rad/s] over dt [s], part of a sample
  // interval of sample_period_s [s].
  void step(const Eigen::Vector3d& corrected_rate, double dt, double sample_period_s);
  const Eigen::Matrix3d& delta_R() const { return dR_; }
  const Matrix6d& covariance() const { return P_; }
  const Eigen::Matrix3d& dR_dbias() const { return dR_db_; }

 private:
  double noise_density_ = 0.0, random_walk_ = 0.0;
  Eigen::Matrix3d dR_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d dR_db_ = Eigen::Matrix3d::Zero();
  Matrix6d P_ = Matrix6d::Zero();
};

}  // namespace avm::fusion

#endif  // AVM_PLUGINS_FUSION_CORE_GYRO_PREINTEGRATION_H_
