// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/error_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace avm::eval {

ErrorStatistics compute_error_statistics(const std::vector<double>& errors) {
  ErrorStatistics stats;
  stats.count = errors.size();
  if (errors.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    stats.rmse = stats.mean = stats.median = stats.max = nan;
    return stats;
  }
  double sum = 0.0;
  double sum_squares = 0.0;
  for (std::size_t k = 0; k < errors.size(); ++k) {
    const double e = errors[k];
    if (!std::isfinite(e) || e < 0.0) {
      throw std::invalid_argument("error " + std::to_string(k) + " is " + std::to_string(e) +
                                  "; errors must be finite and >= 0");
    }
    sum += e;
    sum_squares += e * e;
    stats.max = std::max(stats.max, e);
  }
  const auto n = static_cast<double>(errors.size());
  stats.rmse = std::sqrt(sum_squares / n);
  stats.mean = sum / n;

  std::vector<double> sorted = errors;
  const std::size_t mid = sorted.size() / 2;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(mid), sorted.end());
  stats.median = sorted[mid];
  if (sorted.size() % 2 == 0) {
    // The lower middle value is the largest of the elements before `mid`.
    const double lower =
        *std::max_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(mid));
    stats.median = 0.5 * (lower + stats.median);
  }
  return stats;
}

}  // namespace avm::eval
