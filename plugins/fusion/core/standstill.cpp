// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/fusion/core/standstill.h"

#include <cmath>

namespace avm::fusion {

void attitude_from_gravity(const Eigen::Vector3d& f, double* roll, double* pitch) {
  *roll = std::atan2(f.y(), f.z());
  *pitch = std::atan2(-f.x(), std::hypot(f.y(), f.z()));
}

StandstillDetector::StandstillDetector(const FusionOptions& options) : options_(options) {}

void StandstillDetector::window_attitude(double* roll, double* pitch) const {
  const double n = static_cast<double>(std::max<size_t>(window_.size(), 1));
  attitude_from_gravity(a_sum_ / n, roll, pitch);
}

bool StandstillDetector::add(int64_t stamp_ns, const Eigen::Vector3d& gyro,
                             const Eigen::Vector3d& accel, StandstillEstimate* out) {
  const int64_t window_ns = seconds_to_ns(options_.standstill_window_s);
  window_.push_back({stamp_ns, gyro, accel});
  g_sum_ += gyro;
  g_sq_ += gyro.cwiseProduct(gyro);
  a_sum_ += accel;
  a_sq_ += accel.cwiseProduct(accel);
  while (window_.size() > 1 && window_.front().stamp_ns < stamp_ns - window_ns) {
    const Sample& s = window_.front();
    g_sum_ -= s.gyro;
    g_sq_ -= s.gyro.cwiseProduct(s.gyro);
    a_sum_ -= s.accel;
    a_sq_ -= s.accel.cwiseProduct(s.accel);
    window_.pop_front();
  }
  const double n = static_cast<double>(window_.size());
  const bool spans =
      window_.size() >= 3 && static_cast<double>(stamp_ns - window_.front().stamp_ns) >=
                                 0.9 * static_cast<double>(window_ns);
  bool still = spans;
  if (spans) {
    const Eigen::Vector3d g_var = (g_sq_ - g_sum_.cwiseProduct(g_sum_) / n) / (n - 1.0);
    const Eigen::Vector3d a_var = (a_sq_ - a_sum_.cwiseProduct(a_sum_) / n) / (n - 1.0);
    const double gs = options_.standstill_gyro_stddev, as = options_.standstill_accel_stddev;
    still = g_var.maxCoeff() <= gs * gs && a_var.maxCoeff() <= as * as;
  }
  still_ = still;
  if (!still) {
    run_ = false;
    return false;
  }
  if (!run_) {
    run_ = true;
    run_start_ns_ = window_.front().stamp_ns;
    run_g_ = g_sum_;
    run_a_ = a_sum_;
    run_count_ = static_cast<int64_t>(window_.size());
    estimated_ = false;
  } else {
    run_g_ += gyro;
    run_a_ += accel;
    ++run_count_;
  }
  if (estimated_ || stamp_ns - run_start_ns_ < seconds_to_ns(options_.init_standstill_s)) {
    return false;
  }
  estimated_ = true;
  const double count = static_cast<double>(run_count_);
  out->duration_s = 1e-9 * static_cast<double>(stamp_ns - run_start_ns_);
  out->gyro_bias = run_g_ / count;
  const double var =
      options_.gyro_noise_density * options_.gyro_noise_density / std::max(out->duration_s, 1e-3);
  out->bias_variance = Eigen::Vector3d::Constant(var);
  attitude_from_gravity(run_a_ / count, &out->roll, &out->pitch);
  return true;
}

}  // namespace avm::fusion
