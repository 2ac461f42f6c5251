// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/error_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace avm::eval {
namespace {

TEST(ErrorStatistics, OddCount) {
  const ErrorStatistics s = compute_error_statistics({3.0, 1.0, 4.0, 1.0, 5.0});
  EXPECT_EQ(s.count, 5u);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(52.0 / 5.0));  // (9 + 1 + 16 + 1 + 25) / 5
  EXPECT_DOUBLE_EQ(s.mean, 2.8);
  EXPECT_EQ(s.median, 3.0);
  EXPECT_EQ(s.max, 5.0);
}

TEST(ErrorStatistics, EvenCountMedianIsTheMeanOfTheMiddleTwo) {
  const ErrorStatistics s = compute_error_statistics({10.0, 2.0, 1.0, 3.0});
  EXPECT_EQ(s.median, 2.5);
  EXPECT_EQ(s.max, 10.0);
}

TEST(ErrorStatistics, EmptySetIsNaN) {
  const ErrorStatistics s = compute_error_statistics({});
  EXPECT_EQ(s.count, 0u);
  EXPECT_TRUE(std::isnan(s.rmse));
  EXPECT_TRUE(std::isnan(s.mean));
  EXPECT_TRUE(std::isnan(s.median));
  EXPECT_TRUE(std::isnan(s.max));
}

TEST(ErrorStatistics, RejectsNegativeAndNonFiniteErrors) {
  EXPECT_THROW(compute_error_statistics({1.0, -0.5}), std::invalid_argument);
  EXPECT_THROW(compute_error_statistics({std::nan("")}), std::invalid_argument);
}

}  // namespace
}  // namespace avm::eval
