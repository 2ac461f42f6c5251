// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `imu_wheel` fusion mode: the EKF of imu_wheel_ekf.h over the time-ordered gyro and rear
// wheel samples (sensor_replay.h). Required sensors: IMU | WHEELS.
//   - odom is base_link at the first sample; the filter starts there with the pose exact, the
//     speed 0 ± 1 m/s and the bias 0 ± gyro_initial_bias_stddev (the drive's initial standstill
//     then pins both: the wheels measure zero speed and yaw rate exactly), and each rear wheel's
//     scale error 0 ± wheel_scale_stddev (the gyro then measures their difference while moving).
//   - SLIP: the wheel yaw rate (nominal scales) over slip_window_s disagrees with the
//     bias-corrected gyro's by
//     more than slip_gate_radps; such wheel records are not used (the next used one measures the
//     whole span). STANDSTILL: both rear wheels' ticks unchanged for wheel_stopped_s.
//   - predict(t): the filter advanced to t (the last gyro rate held past the newest sample).
//   - correct(m): a Kalman update of (x, y, yaw) at m.stamp (the samples after it replayed).
//   - preintegrate(from, to): the filter restarted at `from` with the pose exact (speed, bias and
//     residuals as estimated there) and run on the samples to `to`, without corrections: the
//     relative pose with its covariance (bias uncertainty included), observed TRANSLATION |
//     ROTATION, gyro_bias (0, 0, b at from), dR_dgyro_bias(2, 2) = Cov(yaw, b₀)/Var(b₀), the
//     filter's first-order sensitivity of the relative yaw to the starting bias (−(to − from)
//     for pure gyro integration; less where the wheels pinned the yaw).
#ifndef AVM_PLUGINS_FUSION_CORE_IMU_WHEEL_MODE_H_
#define AVM_PLUGINS_FUSION_CORE_IMU_WHEEL_MODE_H_

#include <deque>
#include <string>

#include "plugins/fusion/core/fusion_estimator.h"
#include "plugins/fusion/core/imu_wheel_ekf.h"
#include "plugins/fusion/core/sensor_replay.h"

namespace avm::fusion {

class ImuWheelMode final : public FusionEstimator {
 public:
  ImuWheelMode(const FusionOptions& options, const sdk::Rig* rig);

  uint32_t required_sensors() const override { return AVM_SENSOR_IMU | AVM_SENSOR_WHEELS; }
  void add_imu(const avm_imu_sample& sample) override;
  void add_wheels(const avm_wheel_sample& sample) override;
  avm_stamped_pose predict(int64_t stamp_ns) override;
  void correct(const avm_stamped_pose& measured) override;
  avm_preintegration preintegrate(int64_t from_ns, int64_t to_ns) override;
  avm_fusion_state state() const override;

 private:
  void start_if_needed(int64_t stamp_ns);
  void require_in_history(int64_t stamp_ns, const char* what) const;

  std::string name_ = "imu_wheel";
  FusionOptions options_;
  WheelConfig wheels_;
  ImuConfig imu_;
  RearWheelModel model_;
  EkfNoise noise_;
  StampOrder imu_order_, wheel_order_;
  SensorReplay<ImuWheelEkf> replay_;
  SlipMonitor slip_;
  bool has_record_ = false, has_imu_ = false;
  RearWheelRecord last_record_;
  std::deque<RearWheelRecord> recent_;
  bool slipping_ = false;
  bool has_correction_ = false;
  int64_t correction_ns_ = 0;
  int64_t newest_ns_ = 0, newest_imu_ns_ = 0;
};

}  // namespace avm::fusion

#endif  // AVM_PLUGINS_FUSION_CORE_IMU_WHEEL_MODE_H_
