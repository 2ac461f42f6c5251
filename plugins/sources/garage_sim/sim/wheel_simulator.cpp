// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/wheel_simulator.h"

#include <cmath>

namespace avm::sim {

std::vector<std::string> validate_wheel_params(const WheelParams& p, const WheelGeometry& g) {
  std::vector<std::string> e;
  if (!(p.rate_hz >= 1.0 && p.rate_hz <= 1000.0)) {
    e.push_back("wheels.rate_hz: must be in [1, 1000]");
  }
  if (!(p.radius_error_stddev >= 0.0 && p.radius_error_stddev < 0.1)) {
    e.push_back("wheels.radius_error_stddev: must be in [0, 0.1)");
  }
  if (!(p.slip_per_lateral_accel >= 0.0 && p.slip_per_lateral_accel < 0.2)) {
    e.push_back("wheels.slip_per_lateral_accel: must be in [0, 0.2)");
  }
  if (!(p.slip_noise_stddev >= 0.0 && p.slip_noise_stddev < 0.1)) {
    e.push_back("wheels.slip_noise_stddev: must be in [0, 0.1)");
  }
  for (double r : g.radii_m) {
    if (!(r > 0.05 && r < 2.0)) {
      e.push_back("wheels.radii_m: each must be in (0.05, 2)");
      break;
    }
  }
  if (g.ticks_per_revolution < 1) {
    e.push_back("wheels.ticks_per_revolution: must be ≥ 1");
  }
  if (!(g.front_track_m > 0.1 && g.rear_track_m > 0.1 && g.wheelbase_m > 0.1)) {
    e.push_back("wheels: front_track_m, rear_track_m and wheelbase_m must be > 0.1");
  }
  return e;
}

std::array<double, 4> wheel_speeds(const VehicleState& s, const WheelGeometry& g) {
  const double v = s.speed, w = s.yaw_rate;
  const double sign = v < 0.0 ? -1.0 : 1.0;
  const double lat = w * g.wheelbase_m;
  return {sign * std::hypot(v - w * 0.5 * g.front_track_m, lat),
          sign * std::hypot(v + w * 0.5 * g.front_track_m, lat), v - w * 0.5 * g.rear_track_m,
          v + w * 0.5 * g.rear_track_m};
}

WheelSimulator::WheelSimulator(const Trajectory& trajectory, const WheelGeometry& geometry,
                               const WheelParams& params, uint64_t seed)
    : trajectory_(trajectory),
      geometry_(geometry),
      params_(params),
      rng_(seed, RngStream::kWheelSlip) {
  for (int i = 0; i < 4; ++i) {
    true_radii_[i] = geometry.radii_m[i] * (1.0 + params.radius_error_stddev * rng_.normal(0, i));
  }
}

bool WheelSimulator::next(avm_wheel_sample* out) {
  const int64_t stamp = std::llround(static_cast<double>(index_) * 1e9 / params_.rate_hz);
  if (stamp > trajectory_.end_ns()) {
    return false;
  }
  if (index_ > 0) {
    std::array<double, 4> noise{};
    for (int i = 0; i < 4; ++i) {
      noise[i] = params_.slip_noise_stddev * rng_.normal(static_cast<uint64_t>(index_), i);
    }
    const int64_t step = 1000000;  // 1 ms
    for (int64_t t0 = last_stamp_; t0 < stamp; t0 += step) {
      const int64_t t1 = std::min(stamp, t0 + step);
      const VehicleState s = trajectory_.state_at((t0 + t1) / 2);
      const double slip = params_.slip_per_lateral_accel * std::abs(s.speed * s.yaw_rate);
      const std::array<double, 4> v = wheel_speeds(s, geometry_);
      const double dt = static_cast<double>(t1 - t0) * 1e-9;
      for (int i = 0; i < 4; ++i) {
        angle_[i] += v[i] * (1.0 + slip + noise[i]) / true_radii_[i] * dt;
      }
    }
  }
  out->stamp_ns = stamp;
  for (int i = 0; i < 4; ++i) {
    out->ticks[i] = static_cast<int64_t>(
        std::floor(angle_[i] * static_cast<double>(geometry_.ticks_per_revolution) / (2.0 * M_PI)));
  }
  out->valid_mask = 0xF;
  last_stamp_ = stamp;
  ++index_;
  return true;
}

}  // namespace avm::sim
