// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// test_fusion_mode: SE(2) dead reckoning in `odom` (x, y, yaw; z = 0) for the runtime tests.
//   mode wheel      speed from the rear wheels' mean tick rate, yaw rate from their difference
//                   over the track; needs WHEELS;
//   mode imu        yaw rate from the gyro, speed from `speed_mps` until two corrections give
//                   one (their displacement along the heading over their time difference);
//                   needs IMU;
//   mode imu_wheel  yaw rate from the gyro, speed from the rear wheels; needs IMU | WHEELS.
// The state starts at the identity at the first sample used (in imu_wheel: the first wheel
// sample). It moves along arcs of piecewise-constant speed and yaw rate. A gyro rate holds from
// its sample to the next; a wheel speed is the mean over the interval since the previous wheel
// sample, so it is applied to that interval: in imu_wheel the state is committed at wheel
// stamps, and the gyro samples since the last one wait in a short buffer. predict(t) advances
// a copy of the state through the buffered samples to t with the latest rates; correct()
// resets the state to the measurement. Default geometry matches test_sensor_source's.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"

namespace {

class TestFusionMode final : public avm::sdk::FusionModePlugin {
 public:
  explicit TestFusionMode(const avm::sdk::PluginContext& context)
      : FusionModePlugin(context),
        mode_(parse_mode(params().get_string("mode"))),
        metres_per_tick_(2.0 * M_PI * params().get_double("wheel_radius_m") /
                         static_cast<double>(params().get_int("ticks_per_rev"))),
        track_(params().get_double("track_m")),
        speed_(mode_ == Mode::kImu ? params().get_double("speed_mps") : 0.0) {}

  static avm::sdk::PluginInfo info() {
    using avm::sdk::ParamSpec;
    return {"test_fusion_mode",
            "1.0.0",
            "SE(2) dead reckoning from wheels, gyro or both (runtime tests)",
            {ParamSpec::Enum("mode", "imu_wheel", {"wheel", "imu", "imu_wheel"},
                             "which sensors drive the prediction"),
             ParamSpec::Double("wheel_radius_m", 0.3, "m", "rear wheel radius").range(0.05, 2.0),
             ParamSpec::Double("track_m", 1.6, "m", "rear track").range(0.2, 5.0),
             ParamSpec::Int("ticks_per_rev", 4096, "", "encoder ticks per revolution")
                 .range(1, 10'000'000),
             ParamSpec::Double("speed_mps", 2.0, "m/s", "speed assumed by mode imu")
                 .range(-30.0, 30.0)}};
  }

  uint32_t required_sensors() const override {
    switch (mode_) {
      case Mode::kWheel:
        return AVM_SENSOR_WHEELS;
      case Mode::kImu:
        return AVM_SENSOR_IMU;
      case Mode::kImuWheel:
        return AVM_SENSOR_IMU | AVM_SENSOR_WHEELS;
    }
    return 0;
  }

  void add_imu(const avm_imu_sample& sample) override {
    switch (mode_) {
      case Mode::kWheel:
        return;
      case Mode::kImu:
        advance(&state_, sample.stamp_ns, speed_, yaw_rate_);
        yaw_rate_ = sample.gyro[2];
        return;
      case Mode::kImuWheel:
        if (!state_.started) {  // before the first wheel sample only the latest rate matters
          yaw_rate_ = sample.gyro[2];
          return;
        }
        if (sample.stamp_ns <= (gyro_.empty() ? state_.stamp_ns : gyro_.back().stamp_ns)) {
          return;
        }
        gyro_.push_back({sample.stamp_ns, sample.gyro[2]});
        return;
    }
  }

  void add_wheels(const avm_wheel_sample& sample) override {
    if (mode_ == Mode::kImu) {
      return;
    }
    constexpr uint32_t kRear = (1u << 2) | (1u << 3);
    if ((sample.valid_mask & kRear) != kRear) {
      return;  // no speed without both rear wheels
    }
    if (has_wheels_ && sample.stamp_ns <= last_wheels_.stamp_ns) {
      return;
    }
    if (has_wheels_) {
      const double dt = 1e-9 * static_cast<double>(sample.stamp_ns - last_wheels_.stamp_ns);
      const double left =
          metres_per_tick_ * static_cast<double>(sample.ticks[2] - last_wheels_.ticks[2]);
      const double right =
          metres_per_tick_ * static_cast<double>(sample.ticks[3] - last_wheels_.ticks[3]);
      speed_ = 0.5 * (left + right) / dt;
      if (mode_ == Mode::kWheel) {
        yaw_rate_ = (right - left) / track_ / dt;
      }
    }
    last_wheels_ = sample;
    has_wheels_ = true;
    if (mode_ == Mode::kWheel || !state_.started) {
      advance(&state_, sample.stamp_ns, speed_, yaw_rate_);
      gyro_.clear();
      return;
    }
    // imu_wheel: commit the interval with its mean speed and the gyro samples inside it.
    const size_t used = integrate(&state_, &yaw_rate_, sample.stamp_ns, /*backwards=*/false);
    gyro_.erase(gyro_.begin(), gyro_.begin() + static_cast<std::ptrdiff_t>(used));
  }

  avm_stamped_pose predict(int64_t stamp_ns) override {
    if (corrected_ && stamp_ns < last_correction_.stamp_ns) {
      throw avm::sdk::invalid_argument("predict at " + std::to_string(stamp_ns) +
                                       " ns: before the last correction at " +
                                       std::to_string(last_correction_.stamp_ns) + " ns");
    }
    State predicted = state_;
    double yaw_rate = yaw_rate_;
    integrate(&predicted, &yaw_rate, stamp_ns, /*backwards=*/true);
    avm_stamped_pose pose = to_pose(predicted);
    pose.stamp_ns = stamp_ns;
    return pose;
  }

  void correct(const avm_stamped_pose& measured) override {
    const double* q = measured.pose.rotation_xyzw;
    State next;
    next.started = true;
    next.stamp_ns = measured.stamp_ns;
    next.x = measured.pose.translation[0];
    next.y = measured.pose.translation[1];
    next.yaw =
        std::atan2(2.0 * (q[3] * q[2] + q[0] * q[1]), 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]));
    if (mode_ == Mode::kImu && corrected_ && next.stamp_ns > last_correction_.stamp_ns) {
      const double dt = 1e-9 * static_cast<double>(next.stamp_ns - last_correction_.stamp_ns);
      speed_ = ((next.x - last_correction_.x) * std::cos(last_correction_.yaw) +
                (next.y - last_correction_.y) * std::sin(last_correction_.yaw)) /
               dt;
    }
    state_ = next;
    gyro_.clear();
    last_correction_ = next;
    corrected_ = true;
  }

 private:
  enum class Mode { kWheel, kImu, kImuWheel };
  struct State {
    bool started = false;
    int64_t stamp_ns = 0;
    double x = 0.0, y = 0.0, yaw = 0.0;  // T_odom_base in SE(2) [m, m, rad]
    double distance = 0.0;               // travelled since the last correction [m]
  };

  static Mode parse_mode(const std::string& mode) {
    if (mode == "wheel") {
      return Mode::kWheel;
    }
    if (mode == "imu") {
      return Mode::kImu;
    }
    return Mode::kImuWheel;  // the enum admits nothing else
  }

  // Moves *state to stamp_ns through the buffered gyro samples up to it (the rate *yaw_rate
  // holds until the next sample), at the current speed; returns how many samples it used.
  size_t integrate(State* state, double* yaw_rate, int64_t stamp_ns, bool backwards) const {
    size_t used = 0;
    for (; used < gyro_.size() && gyro_[used].stamp_ns <= stamp_ns; ++used) {
      advance(state, gyro_[used].stamp_ns, speed_, *yaw_rate);
      *yaw_rate = gyro_[used].rate;
    }
    advance(state, stamp_ns, speed_, *yaw_rate, backwards);
    return used;
  }

  // Moves *state to stamp_ns along the arc of `speed` [m/s] and `yaw_rate` [rad/s]; the first
  // call only starts the clock. Samples never move the state backwards; a prediction may (an
  // image stamped before the latest sample).
  static void advance(State* state, int64_t stamp_ns, double speed, double yaw_rate,
                      bool backwards = false) {
    if (!state->started) {
      state->started = true;
      state->stamp_ns = stamp_ns;
      return;
    }
    if (stamp_ns == state->stamp_ns || (stamp_ns < state->stamp_ns && !backwards)) {
      return;
    }
    const double dt = 1e-9 * static_cast<double>(stamp_ns - state->stamp_ns);
    const double dyaw = yaw_rate * dt;
    if (std::fabs(dyaw) > 1e-9) {
      const double r = speed / yaw_rate;
      state->x += r * (std::sin(state->yaw + dyaw) - std::sin(state->yaw));
      state->y -= r * (std::cos(state->yaw + dyaw) - std::cos(state->yaw));
    } else {
      state->x += speed * dt * std::cos(state->yaw + 0.5 * dyaw);
      state->y += speed * dt * std::sin(state->yaw + 0.5 * dyaw);
    }
    state->yaw += dyaw;
    state->distance += std::fabs(speed * dt);
    state->stamp_ns = stamp_ns;
  }

  static avm_stamped_pose to_pose(const State& s) {
    avm_stamped_pose p{};
    p.stamp_ns = s.stamp_ns;
    p.pose.translation[0] = s.x;
    p.pose.translation[1] = s.y;
    p.pose.rotation_xyzw[2] = std::sin(0.5 * s.yaw);
    p.pose.rotation_xyzw[3] = std::cos(0.5 * s.yaw);
    // Diagonal, tangent order (x, y, z, rx, ry, rz): grows with the distance dead-reckoned.
    const double sigma_xy = 0.01 + 0.02 * s.distance, sigma_yaw = 0.001 + 0.005 * s.distance;
    const double diagonal[6] = {sigma_xy * sigma_xy,  sigma_xy * sigma_xy, 1e-6, 1e-6, 1e-6,
                                sigma_yaw * sigma_yaw};
    for (int i = 0; i < 6; ++i) {
      p.covariance.m[i * 6 + i] = diagonal[i];
    }
    return p;
  }

  Mode mode_;
  double metres_per_tick_, track_;
  double speed_;           // [m/s]
  double yaw_rate_ = 0.0;  // [rad/s]
  State state_;
  struct GyroSample {
    int64_t stamp_ns;
    double rate;  // [rad/s]
  };
  // imu_wheel: gyro samples after state_.stamp_ns, in stamp order (a few per wheel interval;
  // the vector keeps its capacity).
  std::vector<GyroSample> gyro_;
  avm_wheel_sample last_wheels_{};
  bool has_wheels_ = false;
  State last_correction_;
  bool corrected_ = false;
};

}  // namespace

AVM_REGISTER_PLUGIN(TestFusionMode)
