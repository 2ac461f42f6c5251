// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The event log and checkpoints every fusion mode is built on: the mode's estimator state S is a
// function of the time-ordered sensor events and the corrections, so predictions at older
// stamps, corrections that arrive late, pre-integration over a past span and samples of one
// sensor that arrive behind the other's are all "restore the checkpoint before t, replay the
// events up to t".
//
//   - events: IMU samples (rates and specific force in base_link), wheel records, estimator-side
//     events (the imu mode's bias estimate) and corrections, in stamp order; at equal stamps IMU
//     first, then the rest in arrival order. A correction is an event like the others, so a
//     sample that arrives late is replayed before it and the correction after it.
//   - S provides: int64_t stamp_ns; void apply(const SensorEvent&) (events with stamp ≥
//     stamp_ns); void advance_to(int64_t t) (t ≥ stamp_ns, extrapolating from the last inputs).
//   - checkpoints: copies of S taken after each non-IMU event and every `imu_stride`-th IMU
//     event; a checkpoint stands for "every event with stamp ≤ its stamp applied". Pruned with
//     the events to history_ns.
//
// Memory: events and checkpoints over history_ns (the modes' history_s). Thread-safety: none.
#ifndef AVM_PLUGINS_FUSION_CORE_SENSOR_REPLAY_H_
#define AVM_PLUGINS_FUSION_CORE_SENSOR_REPLAY_H_

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <deque>
#include <utility>

#include "plugins/fusion/core/planar_pose.h"
#include "plugins/fusion/core/wheel_odometry.h"

namespace avm::fusion {

struct SensorEvent {
  enum Kind { kImu = 0, kWheels = 1, kBias = 2, kCorrection = 3 };
  Kind kind = kImu;
  int64_t stamp_ns = 0;
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   // kImu: [rad/s] base_link; kBias: bias
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // kImu: [m/s²] base_link; kBias: bias var
  RearWheelRecord wheels;                           // kWheels
  bool skip = false;               // kWheels: the mode decided not to use it (slip)
  double roll = 0.0, pitch = 0.0;  // kBias: attitude from gravity [rad] (first one only)
  Pose2 pose;                      // kCorrection: T_odom_base
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // kCorrection: additive, odom
};

// The correction event of a measured T_odom_base (planar part, covariance turned from the right
// perturbation into the additive one); throws naming `what` for a bad pose or covariance.
inline SensorEvent correction_event(const avm_stamped_pose& measured, const char* what) {
  SensorEvent e;
  e.kind = SensorEvent::kCorrection;
  e.stamp_ns = measured.stamp_ns;
  e.pose = from_avm_pose(measured.pose, what);
  e.covariance = right_to_additive(planar_block(measured.covariance, what), e.pose.yaw);
  return e;
}

template <typename S>
class SensorReplay {
 public:
  SensorReplay(int64_t history_ns, int imu_stride) : history_ns_(history_ns), stride_(imu_stride) {}

  // Starts from `initial`: the log applies the events stamped after initial.stamp_ns (a mode
  // starts it 1 ns before its first sample); an event stamped earlier, arriving late, is ignored.
  void start(const S& initial) {
    current_ = initial;
    checkpoints_.clear();
    checkpoints_.push_back(initial);
    started_ = true;
  }
  bool started() const { return started_; }

  // Inserts the event in stamp order and brings the current state up to date.
  void add(const SensorEvent& e) {
    auto it = events_.end();
    while (it != events_.begin() && later((it - 1)->stamp_ns, (it - 1)->kind, e)) {
      --it;
    }
    const bool newest = it == events_.end();
    events_.insert(it, e);
    if (newest && e.stamp_ns >= current_.stamp_ns) {
      current_.apply(e);
      maybe_checkpoint(e);
    } else {
      rebuild_from(e.stamp_ns);
    }
    prune();
  }

  // The state advanced to t (t ≥ the oldest checkpoint).
  S at(int64_t t) const {
    size_t c = checkpoint_before(t, /*inclusive=*/true);
    S s = checkpoints_[c];
    replay(&s, s.stamp_ns, t, /*after_strict=*/true);
    s.advance_to(t);
    return s;
  }

  // Applies the events with t0 < stamp ≤ t1 (t0 ≤ stamp ≤ t1 when !after_strict) to *s (s
  // already at t0). Events are sorted by stamp: the first one is found by bisection.
  // With sensors_only, corrections are skipped (a pre-integration).
  void replay(S* s, int64_t t0, int64_t t1, bool after_strict = true,
              bool sensors_only = false) const {
    for (auto it = first_after(t0, after_strict); it != events_.end() && it->stamp_ns <= t1; ++it) {
      if (!sensors_only || it->kind != SensorEvent::kCorrection) {
        s->apply(*it);
      }
    }
  }

  const S& current() const { return current_; }
  const std::deque<SensorEvent>& events() const { return events_; }
  int64_t oldest_checkpoint_ns() const { return checkpoints_.front().stamp_ns; }

 private:
  // True when an event (stamp, kind) sorts after e.
  static bool later(int64_t stamp, SensorEvent::Kind kind, const SensorEvent& e) {
    if (stamp != e.stamp_ns) {
      return stamp > e.stamp_ns;
    }
    return e.kind == SensorEvent::kImu && kind != SensorEvent::kImu;
  }

  typename std::deque<SensorEvent>::const_iterator first_after(int64_t t, bool strict) const {
    return strict
               ? std::upper_bound(events_.begin(), events_.end(), t,
                                  [](int64_t v, const SensorEvent& e) { return v < e.stamp_ns; })
               : std::lower_bound(events_.begin(), events_.end(), t,
                                  [](const SensorEvent& e, int64_t v) { return e.stamp_ns < v; });
  }

  // The last checkpoint with stamp ≤ t (< t when !inclusive), the first when none is.
  size_t checkpoint_before(int64_t t, bool inclusive) const {
    const auto it = inclusive
                        ? std::upper_bound(checkpoints_.begin(), checkpoints_.end(), t,
                                           [](int64_t v, const S& c) { return v < c.stamp_ns; })
                        : std::lower_bound(checkpoints_.begin(), checkpoints_.end(), t,
                                           [](const S& c, int64_t v) { return c.stamp_ns < v; });
    return it == checkpoints_.begin() ? 0 : static_cast<size_t>(it - checkpoints_.begin()) - 1;
  }

  void maybe_checkpoint(const SensorEvent& e) {
    if (e.kind == SensorEvent::kImu && ++imu_count_ < stride_) {
      return;
    }
    imu_count_ = 0;
    checkpoints_.push_back(current_);
  }

  // An event at `t` arrived behind the current state: restart from the last checkpoint older
  // than t (the first one when none is).
  void rebuild_from(int64_t t) {
    const size_t c = checkpoint_before(t, /*inclusive=*/false);
    checkpoints_.resize(c + 1);
    current_ = checkpoints_.back();
    imu_count_ = 0;
    for (auto it = first_after(current_.stamp_ns, true); it != events_.end(); ++it) {
      current_.apply(*it);
      maybe_checkpoint(*it);
    }
  }

  void prune() {
    if (events_.empty()) {
      return;
    }
    const int64_t oldest = events_.back().stamp_ns - history_ns_;
    while (checkpoints_.size() > 1 && checkpoints_[1].stamp_ns <= oldest) {
      checkpoints_.pop_front();
    }
    const int64_t keep_from = checkpoints_.front().stamp_ns;
    while (!events_.empty() && events_.front().stamp_ns < keep_from &&
           events_.front().stamp_ns < oldest) {
      events_.pop_front();
    }
  }

  int64_t history_ns_;
  int stride_;
  int imu_count_ = 0;
  bool started_ = false;
  S current_{};
  std::deque<SensorEvent> events_;
  std::deque<S> checkpoints_;
};

}  // namespace avm::fusion

#endif  // AVM_PLUGINS_FUSION_CORE_SENSOR_REPLAY_H_
