// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `wheel` fusion mode: planar dead reckoning from the rear wheel pair (wheel_odometry.h).
// Required sensors: WHEELS only. IMU samples are optional: when given, they serve the slip
// check alone (AVM_FUSION_SLIP when the wheels' yaw rate over slip_window_s differs from the
// gyro's by more than slip_gate_radps; the gyro's z bias is the mean rate over the last
// standstill ≥ 1 s, zero before one) and never move the pose.
//
// State: T_odom_base = anchor ∘ Δ, the anchor being the start (identity at the first wheel
// record: `odom` is base_link there) or the last correction, Δ the wheel integrator since it.
// predict(t): Δ advanced through the records up to t, then extrapolated past the newest record
// with the rear wheels' mean tick rates over the last 0.2 s (their quantization variance,
// 2·m²/12 over the window, times the extrapolated time², is added to each wheel's increment).
// Covariance: the anchor's, composed with Δ's (additive, rotated into odom, then right
// perturbation; planar_pose.h).
// correct(m): a RESET: the anchor becomes the measured pose with its (x, y, rz) covariance and Δ
// restarts at m.stamp (the residual states keep their variance); the wheels carry no absolute
// information, so a blend would only average the measurement with dead reckoning it already
// supersedes.
// preintegrate(from, to): Δ from `from` to `to` with the covariance of (x, y, yaw), observed
// TRANSLATION | ROTATION, gyro_bias and dR_dgyro_bias zero. Both stamps within the retained
// history (history_s) and ≤ the newest wheel record.
// A wheel sample missing a rear wheel (valid_mask bits 2, 3) is skipped; cumulative ticks make
// the next complete sample cover the gap.
#ifndef AVM_PLUGINS_FUSION_CORE_WHEEL_MODE_H_
#define AVM_PLUGINS_FUSION_CORE_WHEEL_MODE_H_

#include <deque>
#include <optional>
#include <string>

#include "plugins/fusion/core/fusion_estimator.h"
#include "plugins/fusion/core/sensor_replay.h"
#include "plugins/fusion/core/wheel_odometry.h"

namespace avm::fusion {

class WheelMode final : public FusionEstimator {
 public:
  WheelMode(const FusionOptions& options, const sdk::Rig* rig);

  uint32_t required_sensors() const override { return AVM_SENSOR_WHEELS; }
  void add_imu(const avm_imu_sample& sample) override;
  void add_wheels(const avm_wheel_sample& sample) override;
  avm_stamped_pose predict(int64_t stamp_ns) override;
  void correct(const avm_stamped_pose& measured) override;
  avm_preintegration preintegrate(int64_t from_ns, int64_t to_ns) override;
  avm_fusion_state state() const override;

  // The estimator state the replay log advances (public for SensorReplay).
  struct State {
    int64_t stamp_ns = 0;
    const RearWheelModel* model = nullptr;
    bool has_record = false;
    RearWheelRecord last;                // the base of the next step (may be virtual)
    std::deque<RearWheelRecord> window;  // real records of the last 0.2 s
    Pose2 anchor;
    Eigen::Matrix3d P_anchor = Eigen::Matrix3d::Zero();  // additive, odom
    WheelIntegrator delta;
    void apply(const SensorEvent& e);
    void advance_to(int64_t t);
    Pose2 pose() const;
    Eigen::Matrix3d covariance() const;  // additive, odom
    // Mean tick rates [ticks/s] over the window and its span [s]; false with < 2 records.
    bool tick_rates(double* left, double* right, double* span_s) const;
  };

 private:
  void require_after_correction(int64_t stamp_ns, const char* what) const;

  std::string name_ = "wheel";
  FusionOptions options_;
  WheelConfig wheels_;
  std::optional<ImuConfig> rig_imu_;  // T_base_imu when the rig has an IMU
  RearWheelModel model_;
  StampOrder imu_order_, wheel_order_;
  SensorReplay<State> replay_;
  SlipMonitor slip_;
  bool has_record_ = false;
  RearWheelRecord last_record_;
  std::deque<RearWheelRecord> recent_;  // records over the slip window, for the slip check
  bool slipping_ = false;
  bool has_correction_ = false;
  int64_t correction_ns_ = 0;
  int64_t newest_ns_ = 0;
  // Gyro z bias from standstills (only with IMU samples).
  double bias_z_ = 0.0, still_sum_ = 0.0;
  int64_t still_count_ = 0, still_since_ns_ = -1;
};

}  // namespace avm::fusion

#endif  // AVM_PLUGINS_FUSION_CORE_WHEEL_MODE_H_
