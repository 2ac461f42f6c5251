// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `imu_wheel` mode's extended Kalman filter (planar; frames: odom, base_link).
//
// State s = (x, y, θ, v, b, D, Φ, q_L, q_R, b₀, e_L, e_R):
//   x, y, θ   T_odom_base [m, m, rad];  v the speed along base_link x [m/s];  b the gyro z bias
//   [rad/s];  D, Φ the distance [m] and yaw change [rad] since the last wheel update (reset to 0
//   by each: they turn the interval measurements into functions of the state);  q_L, q_R the
//   rear encoders' quantization residuals at the last wheel update, minus their mean m/2
//   (wheel_odometry.h: carrying them keeps the quantization error of distances from
//   accumulating);  b₀ a clone of b taken at a pre-integration's start (unused otherwise), for
//   the rotation's bias Jacobian;  e_L, e_R the rear wheels' relative scale errors (a measured
//   distance is (1 + e)·the true one: the tyre's radius error, fixed for a drive), prior
//   0 ± wheel_scale_stddev. Their difference biases the wheels' yaw rate by (e_R − e_L)·v/t_r,
//   which the gyro (its bias known from standstills) makes observable; their mean, the
//   distance scale, only pose corrections observe.
// Prediction, driven by the gyro's z rate in base_link ω_m (trapezoidal mean of two samples; the
// last rate held past the newest sample), ω = ω_m − b, θ_m = θ + ω·Δt/2:
//   x += v·cos θ_m·Δt,  y += v·sin θ_m·Δt,  θ += ω·Δt,  D += v·Δt,  Φ += ω·Δt,
//   v: random walk, Q_v = σ_v²·Δt (speed_random_walk);  b: random walk, Q_b = σ_bw²·Δt/w1;
//   the gyro white noise enters through ω with Var = σ_g²/Δt_s/w1 per sample (Kalibr density σ_g
//   → discrete σ_g²·f_s), i.e. σ_g²·Δt/w1 on θ and Φ over a full sample interval.
// Wheel measurement at each rear-wheel record (interval Δt_w since the last used one):
//   z_v = (d_L + d_R)/(2Δt_w),  z_ω = (d_R − d_L)/(t_r·Δt_w),  d = Δticks·m,
//   with d_L = (1 + e_L)·(D − t_r·Φ/2) − f_L·(q_L' − q_L) + ν_L (and R with +Φ, e_R): q' the residual at this
//   record, a new state of prior Var m²/12/w2 (f = 1 when the residual is drawn afresh, see
//   wheel_odometry.h), ν the slip noise, Var σ_s²·d²/w2. (σ²/w2: the paper's wheel weight.)
//   Update in Joseph form, then D = Φ = 0 and q ← q'.
// Correction: (x, y, θ) measured with its covariance (additive, odom), innovation wrapped.
// Slip: a wheel record flagged by the mode is not used; D and Φ keep integrating, so the next
// used record measures the whole span.
#ifndef AVM_PLUGINS_FUSION_CORE_IMU_WHEEL_EKF_H_
#define AVM_PLUGINS_FUSION_CORE_IMU_WHEEL_EKF_H_

#include <Eigen/Core>

#include "plugins/fusion/core/fusion_estimator.h"
#include "plugins/fusion/core/planar_pose.h"
#include "plugins/fusion/core/sensor_replay.h"
#include "plugins/fusion/core/wheel_odometry.h"

namespace avm::fusion {

struct EkfNoise {
  double gyro_noise_density = 0.0;  // σ_g [rad/s/√Hz]
  double gyro_random_walk = 0.0;    // σ_bw [rad/s²/√Hz]
  double speed_random_walk = 0.0;   // σ_v [m/s/√s]
  double wheel_scale_stddev = 0.0;  // prior σ of e_L and e_R (0: the scales are fixed at 1)
  double w1 = 1.0, w2 = 1.0;
};

class ImuWheelEkf {
 public:
  static constexpr int kN = 12;
  enum Index { kX = 0, kY, kTheta, kV, kB, kD, kPhi, kQL, kQR, kB0, kEL, kER };
  using Vector = Eigen::Matrix<double, kN, 1>;
  using Matrix = Eigen::Matrix<double, kN, kN>;

  // Initial: pose identity (exact), speed 0 ± speed_stddev, bias 0 ± bias_stddev, wheel scale
  // errors 0 ± noise->wheel_scale_stddev.
  ImuWheelEkf(const EkfNoise* noise, const RearWheelModel* wheels, double speed_stddev,
              double bias_stddev);
  ImuWheelEkf() = default;

  // SensorReplay's State interface.
  int64_t stamp_ns = 0;
  void apply(const SensorEvent& e);
  void advance_to(int64_t t);

  void correct_pose(const Pose2& measured, const Eigen::Matrix3d& P_additive);
  // Pose exact at the identity, b₀ = b; for a pre-integration's start.
  void relativize();

  Pose2 pose() const { return {x_[kX], x_[kY], x_[kTheta]}; }
  Eigen::Matrix3d pose_covariance() const { return P_.topLeftCorner<3, 3>(); }  // additive
  const Vector& mean() const { return x_; }
  const Matrix& covariance() const { return P_; }
  double yaw_rate() const { return has_imu_ ? rate_ - x_[kB] : 0.0; }
  // Whether the last used wheel record found both wheels standing still.
  bool wheels_still() const { return wheels_still_; }

 private:
  void propagate(double dt, double mean_rate, double sample_period_s);
  void wheel_update(const RearWheelRecord& r);

  const EkfNoise* noise_ = nullptr;
  const RearWheelModel* wheels_ = nullptr;
  Vector x_ = Vector::Zero();
  Matrix P_ = Matrix::Zero();
  bool has_imu_ = false;
  int64_t imu_stamp_ns_ = 0;
  double rate_ = 0.0;  // last gyro z rate [rad/s]
  double imu_period_s_ = 0.005;
  bool has_record_ = false;
  bool wheels_still_ = false;
  RearWheelRecord last_;
};

}  // namespace avm::fusion

#endif  // AVM_PLUGINS_FUSION_CORE_IMU_WHEEL_EKF_H_
