// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The simulated wheel encoders: four wheels (front left, front right, rear left, rear right),
// signed cumulative ticks at rate_hz. Each wheel's contact point moves with the body:
//   rear  (0, ±t_r/2):  v_i = v ∓ ω·t_r/2                       (left: −, right: +)
//   front (L, ±t_f/2):  v_i = sign(v)·|(v ∓ ω·t_f/2, ω·L)|      (Ackermann: the steered wheel
//                        rolls along its own path about the instantaneous centre)
// The wheel turns by ∫ v_i·(1 + slip)/r_true dt with the TRUE radius r_true = r_nominal·(1 + e_i)
// (e_i ~ N(0, radius_error_stddev²), fixed for the drive) and slip = slip_per_lateral_accel·
// |a_lat| + N(0, slip_noise_stddev²) per sample (cornering makes the tyres rotate more per
// metre). ticks = floor(angle·tpr/2π), 0 at the start. Integrated with 1 ms midpoint steps.
//
// Randomness: CounterRng (seed, kWheelSlip): frame 0 lane 0 the radius errors, frame k (k ≥ 1)
// the k-th sample's slip noise; index = wheel. Thread-safety: one thread per instance.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_WHEEL_SIMULATOR_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_WHEEL_SIMULATOR_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "plugins/sources/garage_sim/sim/rng.h"
#include "plugins/sources/garage_sim/sim/trajectory.h"

namespace avm::sim {

// The rig's wheels (nominal values, rig.yaml `wheels`).
struct WheelGeometry {
  std::array<double, 4> radii_m{0.31, 0.31, 0.31, 0.31};  // [m] FL, FR, RL, RR
  int64_t ticks_per_revolution = 96;
  double front_track_m = 1.6;  // [m]
  double rear_track_m = 1.6;   // [m]
  double wheelbase_m = 2.8;    // [m]
};

struct WheelParams {
  double rate_hz = 50.0;                  // [Hz]
  double radius_error_stddev = 0.005;     // relative, per wheel, fixed for the drive
  double slip_per_lateral_accel = 0.015;  // [1/(m/s²)] extra rotation per m/s² of lateral accel
  double slip_noise_stddev = 0.002;       // relative, per wheel and sample
};

std::vector<std::string> validate_wheel_params(const WheelParams& params,
                                               const WheelGeometry& geometry);

// Signed speeds of the four contact points [m/s] (order FL, FR, RL, RR).
std::array<double, 4> wheel_speeds(const VehicleState& state, const WheelGeometry& geometry);

class WheelSimulator {
 public:
  WheelSimulator(const Trajectory& trajectory, const WheelGeometry& geometry,
                 const WheelParams& params, uint64_t seed);
  bool next(avm_wheel_sample* out);  // false once past the trajectory's end
  const std::array<double, 4>& true_radii() const { return true_radii_; }

 private:
  const Trajectory& trajectory_;
  WheelGeometry geometry_;
  WheelParams params_;
  CounterRng rng_;
  std::array<double, 4> true_radii_{};
  std::array<double, 4> angle_{};  // [rad]
  int64_t index_ = 0;
  int64_t last_stamp_ = 0;
};

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_WHEEL_SIMULATOR_H_
