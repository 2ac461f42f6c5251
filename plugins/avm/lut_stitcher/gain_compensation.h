// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Per-camera exposure gains from the blend bands (Brown & Lowe 2007, §6; OpenCV's
// GainCompensator): with I_ab the mean intensity of camera a over the band it shares with b and
// N_ab the band's pixel count, the gains g minimize
//   sum over pairs N_ab ((g_a I_ab - g_b I_ba)^2 / sigma_n^2 + ((1 - g_a)^2 + (1 - g_b)^2) /
//   sigma_g^2),
// a linear least-squares problem (n x n normal equations). The prior keeps gains near 1 and
// fixes the overall scale; a camera in no band keeps gain 1. Deterministic, allocation-free
// apart from its small result.
#ifndef AVM_PLUGINS_AVM_LUT_STITCHER_GAIN_COMPENSATION_H_
#define AVM_PLUGINS_AVM_LUT_STITCHER_GAIN_COMPENSATION_H_

#include <string>
#include <vector>

namespace avm::stitch {

struct GainOptions {
  double noise_stddev = 3.0;  // sigma_n [grey levels]: intensity difference tolerated in a band
  double prior_stddev = 0.1;  // sigma_g: how far a gain may stray from 1
  double smoothing = 0.0;     // in [0, 1): g_t = s g_{t-1} + (1 - s) g_new; 0 = none
};

// Every problem, each naming its parameter key; empty when valid.
std::vector<std::string> validate_gain_options(const GainOptions& options);

// One blend band between cameras a and b.
struct BandOverlap {
  int a = 0;
  int b = 0;
  double count = 0.0;   // pixels
  double mean_a = 0.0;  // [grey levels] camera a's mean intensity over the band
  double mean_b = 0.0;
};

// The gains of `cameras` cameras; throws std::invalid_argument for a camera index out of range.
std::vector<double> solve_gains(int cameras, const std::vector<BandOverlap>& overlaps,
                                const GainOptions& options);

}  // namespace avm::stitch

#endif  // AVM_PLUGINS_AVM_LUT_STITCHER_GAIN_COMPENSATION_H_
