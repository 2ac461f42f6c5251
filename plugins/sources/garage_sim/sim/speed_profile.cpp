// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/speed_profile.h"

#include <algorithm>
#include <cmath>

namespace avm::sim {
namespace {

// Centred moving average of width w samples (odd), zero outside; grows `v` by (w−1)/2 a side.
std::vector<double> box_filter(const std::vector<double>& v, int w) {
  const int half = w / 2;
  const int n = static_cast<int>(v.size());
  std::vector<double> cum(n + 1, 0.0);
  for (int i = 0; i < n; ++i) {
    cum[i + 1] = cum[i] + v[i];
  }
  std::vector<double> out(n + 2 * half, 0.0);
  for (int j = 0; j < n + 2 * half; ++j) {
    const int lo = std::clamp(j - 2 * half, 0, n);
    const int hi = std::clamp(j + 1, 0, n);
    out[j] = (cum[hi] - cum[lo]) / w;
  }
  return out;
}

}  // namespace

LegProfile plan_leg_profile(const std::vector<double>& v_cap, double ds, const SpeedLimits& limits,
                            double dt) {
  LegProfile out;
  const size_t n = v_cap.size();
  if (n < 2) {
    out.s = {0.0};
    out.v = {0.0};
    out.a = {0.0};
    return out;
  }
  const double length = ds * static_cast<double>(n - 1);
  std::vector<double> v2(n);
  for (size_t i = 0; i < n; ++i) {
    v2[i] = v_cap[i] * v_cap[i];
  }
  v2.front() = 0.0;
  v2.back() = 0.0;
  for (size_t i = 1; i < n; ++i) {
    v2[i] = std::min(v2[i], v2[i - 1] + 2.0 * limits.max_accel_mps2 * ds);
  }
  for (size_t i = n - 1; i-- > 0;) {
    v2[i] = std::min(v2[i], v2[i + 1] + 2.0 * limits.max_decel_mps2 * ds);
  }
  // Time at each s sample: exact for constant acceleration between samples.
  std::vector<double> t(n, 0.0);
  for (size_t i = 1; i < n; ++i) {
    const double vs = std::sqrt(v2[i - 1]) + std::sqrt(v2[i]);
    t[i] = t[i - 1] + (vs > 1e-12 ? 2.0 * ds / vs : 0.0);
  }
  // Speed on the time grid: v = ds/dt of the inverse of t(s), by interpolation.
  const size_t steps = static_cast<size_t>(std::ceil(t.back() / dt)) + 1;
  std::vector<double> v(steps, 0.0);
  size_t j = 0;
  for (size_t k = 0; k < steps; ++k) {
    const double tk = std::min(static_cast<double>(k) * dt, t.back());
    while (j + 2 < n && t[j + 1] < tk) {
      ++j;
    }
    const double span = t[j + 1] - t[j];
    const double u = span > 0.0 ? std::clamp((tk - t[j]) / span, 0.0, 1.0) : 0.0;
    v[k] = (1.0 - u) * std::sqrt(v2[j]) + u * std::sqrt(v2[j + 1]);
  }
  v.back() = 0.0;
  const int w = std::max(1, static_cast<int>(std::lround(limits.smoothing_s / dt))) | 1;
  v = box_filter(box_filter(v, w), w);
  // Integrate (trapezoid) and rescale so the leg ends exactly at its length.
  out.s.assign(v.size(), 0.0);
  for (size_t k = 1; k < v.size(); ++k) {
    out.s[k] = out.s[k - 1] + 0.5 * (v[k - 1] + v[k]) * dt;
  }
  const double scale = out.s.back() > 0.0 ? length / out.s.back() : 1.0;
  for (size_t k = 0; k < v.size(); ++k) {
    out.s[k] *= scale;
    v[k] *= scale;
  }
  out.a.assign(v.size(), 0.0);
  for (size_t k = 1; k + 1 < v.size(); ++k) {
    out.a[k] = (v[k + 1] - v[k - 1]) / (2.0 * dt);
  }
  out.v = std::move(v);
  return out;
}

}  // namespace avm::sim
