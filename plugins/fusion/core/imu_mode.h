// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `imu` fusion mode: attitude by gyro integration, translation from the speed the
// corrections imply. Required sensors: IMU.
//
// Start-up (standstill.h): the mode waits for init_standstill_s of standstill, then sets the
// gyro bias to the mean rate, roll and pitch from gravity, yaw 0 (odom = base_link's floor
// projection there), velocity 0. The bias is estimated at that initial standstill only (see
// standstill.h for why a later still window is not trusted); its random walk is then carried.
// If the vehicle never stands still, it initializes after init_timeout_s anyway, with ZERO bias
// (variance gyro_initial_bias_stddev²) and roll/pitch from the last window's mean specific
// force, and logs a warning; state() then reports initialized with gyro_bias exactly zero.
// Until initialized, predict() returns the odom origin (the vehicle is taken as standing) and
// state().initialized is 0.
//
// Propagation, per pair of samples (trapezoidal mean rate ω̄ − b̂ in base_link):
//   R_odom_base' = R·Exp((ω̄ − b̂)·Δt);
//   translation: after two corrections, p' = p + s·(cos ψ, sin ψ)·Δt with ψ the mid-step yaw and
//   s the speed along the heading between the last two corrections (Δp·h/Δt); before, strapdown
//   (p' = p + v·Δt + a·Δt²/2, v' = v + a·Δt, a = R·f − g·e_z, the accelerometer bias not
//   estimated), reported for completeness only.
// Planar covariance: a 5-state error (x, y, ψ, s, b_z) propagated with the same Jacobians
// (gyro white noise σ_g²·Δt on ψ, speed random walk speed_random_walk²·Δt on s, bias walk
// σ_bw²·Δt; in strapdown the speed error grows by the same random walk, an approximation).
// correct(m): a RESET of (x, y, yaw) to the measurement with its covariance (roll/pitch kept);
// the speed s then comes from this and the previous correction, Var s = hᵀ(P_xy + P'_xy)h/Δt²
// + speed_random_walk²·Δt/3.
// preintegrate(from, to): the gyro's ΔR with its 3×3 covariance (bias uncertainty at `from`
// and the walk included; gyro_preintegration.h) and dR_dgyro_bias, gyro_bias b̂ at from;
// observed ROTATION only: the translation (the mode's prediction, not a measurement) carries
// the variance kUnobservedVariance [m²]. A span starting before the initialization is refused
// (AVM_ERROR_RUNTIME): there is no bias estimate to integrate with.
#ifndef AVM_PLUGINS_FUSION_CORE_IMU_MODE_H_
#define AVM_PLUGINS_FUSION_CORE_IMU_MODE_H_

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>

#include "plugins/fusion/core/fusion_estimator.h"
#include "plugins/fusion/core/gyro_preintegration.h"
#include "plugins/fusion/core/planar_pose.h"
#include "plugins/fusion/core/sensor_replay.h"
#include "plugins/fusion/core/standstill.h"

namespace avm::fusion {

inline constexpr double kUnobservedVariance = 1e4;  // [m²]

class ImuMode final : public FusionEstimator {
 public:
  // `warn` receives the timeout warning (may be empty).
  ImuMode(const FusionOptions& options, const sdk::Rig* rig,
          std::function<void(const std::string&)> warn = {});

  uint32_t required_sensors() const override { return AVM_SENSOR_IMU; }
  void add_imu(const avm_imu_sample& sample) override;
  void add_wheels(const avm_wheel_sample& sample) override;
  avm_stamped_pose predict(int64_t stamp_ns) override;
  void correct(const avm_stamped_pose& measured) override;
  avm_preintegration preintegrate(int64_t from_ns, int64_t to_ns) override;
  avm_fusion_state state() const override;

  using Matrix5d = Eigen::Matrix<double, 5, 5>;
  struct State {
    const FusionOptions* options = nullptr;
    int64_t stamp_ns = 0;
    bool initialized = false, has_imu = false;
    int64_t imu_stamp_ns = 0;
    double period_s = 0.005;
    Eigen::Vector3d rate = Eigen::Vector3d::Zero(), accel = Eigen::Vector3d::Zero();
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // R_odom_base
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
    Eigen::Vector3d bias = Eigen::Vector3d::Zero(), bias_variance = Eigen::Vector3d::Zero();
    Matrix5d P = Matrix5d::Zero();  // (x, y, ψ, s, b_z), additive, odom
    bool has_speed = false;
    double speed = 0.0;
    bool has_correction = false;
    int64_t correction_ns = 0;
    Pose2 correction;
    Eigen::Matrix3d correction_P = Eigen::Matrix3d::Zero();
    std::optional<GyroIntegrator> pre;  // set during a pre-integration
    void apply(const SensorEvent& e);
    void advance_to(int64_t t);
    void correct(const SensorEvent& e);  // kCorrection
    void step(const Eigen::Vector3d& mean_rate, const Eigen::Vector3d& mean_accel, double dt);
    double yaw() const;
    double forward_speed() const;
  };

 private:
  void require_in_history(int64_t stamp_ns, const char* what) const;

  std::string name_ = "imu";
  FusionOptions options_;
  ImuConfig imu_;
  std::function<void(const std::string&)> warn_;
  StampOrder imu_order_, wheel_order_;
  SensorReplay<State> replay_;
  StandstillDetector detector_;
  bool initialized_ = false;
  int64_t first_ns_ = 0, newest_ns_ = 0, init_ns_ = 0;
  bool has_imu_ = false;
  bool has_correction_ = false;
  int64_t correction_ns_ = 0;
};

}  // namespace avm::fusion

#endif  // AVM_PLUGINS_FUSION_CORE_IMU_MODE_H_
