// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Planar wheel odometry from the rear pair, with an honest model of tick quantization.
//
// Kinematics (differential drive about the rear-axle centre, base_link's origin): over one
// interval the rear left/right contact points travel d_L, d_R [m] (ticks × 2π·r/tpr), so
//   ds = (d_L + d_R)/2,  dθ = (d_R − d_L)/t_r,
//   x' = x + ds·cos(θ + dθ/2),  y' = y + ds·sin(θ + dθ/2),  θ' = θ + dθ      (midpoint arc).
// The front pair is not used. It rolls about the same instantaneous centre through Ackermann
// geometry, v_f = sign(v)·|(v ∓ ω·t_f/2, ω·L)| (wheel_simulator.h), i.e. it measures the same two
// unknowns (v, ω) through a nonlinear, steering-dependent relation, from steered tyres that scrub
// and slip more than the rear ones; the rear pair determines (v, ω) on its own, and adding the
// front pair would need the correlation of its errors with the rear's. Ignoring it is exact for
// the model and keeps the covariance honest.
//
// Error model (wheel w, interval k, m_w = metres per tick):
//   cumulative ticks n = floor(a/m_w) of the true rolled distance a, so a = n·m_w + q with the
//   residual q ∈ [0, m_w), taken uniform: Var q = m_w²/12. The measured increment then errs by
//   δd = q_k − q_{k−1} − n_k·d  (true − measured), n_k ~ N(0, σ_s²) the per-sample slip noise
//   (simulator: d_meas = d_true·(1 + n)). The residuals are carried as error states, so the
//   quantization error of a distance does not accumulate: over any span it is q_end − q_start
//   (at most one tick at each end). A residual is drawn afresh only when the wheel may have
//   moved: its ticks changed in the interval or within `stopped_s` before its end; a wheel whose
//   ticks stood still longer keeps its residual (standing still: the increment is exact).
// The integrator propagates the 5-dimensional error e = (δx, δy, δθ, q_L, q_R) of the
// additive error in the start frame: e' = J·(e, q_L', q_R', n_L, n_R), P' = J·C·Jᵀ.
//
// Units: metres, radians, ticks as double (interpolated counts are fractional).
#ifndef AVM_PLUGINS_FUSION_CORE_WHEEL_ODOMETRY_H_
#define AVM_PLUGINS_FUSION_CORE_WHEEL_ODOMETRY_H_

#include <Eigen/Core>
#include <cstdint>
#include <deque>

#include "plugins/fusion/core/fusion_estimator.h"
#include "plugins/fusion/core/planar_pose.h"

namespace avm::fusion {

using Matrix5d = Eigen::Matrix<double, 5, 5>;

// The rear wheels' conversion and noise.
struct RearWheelModel {
  double metres_per_tick_left = 0.0;   // [m]
  double metres_per_tick_right = 0.0;  // [m]
  double track_m = 0.0;                // [m] rear track
  double slip_noise_stddev = 0.0;      // relative, per wheel and sample
  double stopped_ns = 0.0;             // [ns] wheel_stopped_s

  RearWheelModel() = default;
  RearWheelModel(const WheelConfig& wheels, const FusionOptions& options);
  double quantization_variance_left() const;   // m_L²/12 [m²]
  double quantization_variance_right() const;  // m_R²/12 [m²]
};

// One used wheel sample: base-time stamp, rear ticks (fractional for a virtual record at an
// extrapolated stamp), and the stamp of each wheel's last tick change (decided on arrival, so
// replays are deterministic).
struct RearWheelRecord {
  int64_t stamp_ns = 0;
  double ticks_left = 0.0;
  double ticks_right = 0.0;
  int64_t last_change_left_ns = 0;
  int64_t last_change_right_ns = 0;
};

// The record of a sample (both rear wheels valid) following `previous` (null for the first).
RearWheelRecord make_wheel_record(const RearWheelRecord* previous, int64_t stamp_ns,
                                  int64_t ticks_left, int64_t ticks_right);
// Whether each wheel's residual is drawn afresh over the interval from → to (see above).
bool fresh_left(const RearWheelRecord& from, const RearWheelRecord& to, const RearWheelModel& m);
bool fresh_right(const RearWheelRecord& from, const RearWheelRecord& to, const RearWheelModel& m);

class WheelIntegrator {
 public:
  WheelIntegrator() = default;
  explicit WheelIntegrator(const RearWheelModel& model) : model_(model) { reset(); }
  // Δ = identity; the residuals at the start get their prior m²/12.
  void reset();
  // Δ = identity with zero covariance; the residuals keep their covariance (a new start).
  void restart();
  // One interval from `from` to `to` (ticks of the two ends). extra_variance [m²] is added to
  // each wheel's increment (extrapolation beyond the newest sample).
  void step(const RearWheelRecord& from, const RearWheelRecord& to, double extra_variance = 0.0);
  const Pose2& delta() const { return delta_; }      // T_start_current
  const Matrix5d& covariance() const { return P_; }  // of (δx, δy, δθ, q_L, q_R), additive
  Eigen::Matrix3d pose_covariance() const { return P_.topLeftCorner<3, 3>(); }

 private:
  RearWheelModel model_;
  Pose2 delta_;
  Matrix5d P_ = Matrix5d::Zero();
};

// Compares the wheels' yaw change with the gyro's over a window (slip detection): gyro z rates
// in base_link are integrated with the trapezoidal rule. Keeps window + 1 s of gyro samples.
class SlipMonitor {
 public:
  explicit SlipMonitor(double window_s = 0.5, double gate_radps = 0.05)
      : window_ns_(seconds_to_ns(window_s)), gate_(gate_radps) {}
  void add_gyro(int64_t stamp_ns, double rate_z);
  // The gyro yaw change over [t0, t1] minus bias·(t1 − t0); false when the samples do not
  // cover the span.
  bool gyro_yaw_change(int64_t t0, int64_t t1, double bias, double* out) const;
  // Evaluates the latest wheel records (newest last): SLIP when the window's mean yaw rates
  // disagree beyond the gate. No gyro data: never slipping.
  bool slipping(const std::deque<RearWheelRecord>& records, double track_m, double m_left,
                double m_right, double bias) const;
  int64_t window_ns() const { return window_ns_; }

 private:
  struct Rate {
    int64_t stamp_ns;
    double rate;
  };
  int64_t window_ns_;
  double gate_;
  std::deque<Rate> gyro_;
};

}  // namespace avm::fusion

#endif  // AVM_PLUGINS_FUSION_CORE_WHEEL_ODOMETRY_H_
