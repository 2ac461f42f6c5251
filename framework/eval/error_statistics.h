// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#pragma once

#include <cstddef>
#include <vector>

namespace avm::eval {

// Summary of a set of non-negative errors, in the errors' unit. All fields are NaN (and
// count 0) for an empty set.
struct ErrorStatistics {
  std::size_t count = 0;
  double rmse = 0.0;    // sqrt(1/n sum e^2)
  double mean = 0.0;    // 1/n sum e
  double median = 0.0;  // middle value; the mean of the two middle values when n is even
  double max = 0.0;
};

// Statistics of `errors` (any order). Throws std::invalid_argument when an error is negative
// or not finite.
ErrorStatistics compute_error_statistics(const std::vector<double>& errors);

}  // namespace avm::eval
