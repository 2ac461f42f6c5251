// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Cross-checks compute_ate against the independent numpy implementation in
// tests/reference/ate_reference.py on the fixtures of tests/data/eval: both read the same TUM
// files, and every reported number must agree within 1e-9 m.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "framework/eval/ate.h"
#include "framework/io/tum_trajectory.h"

#ifndef AVM_REFERENCE_PYTHON
#error "AVM_REFERENCE_PYTHON (an interpreter with numpy) must be defined"
#endif

namespace avm::eval {
namespace {

constexpr double kToleranceM = 1e-9;

struct Case {
  const char* fixture;  // tests/data/eval/<fixture>_{gt,est}.txt
  const char* align;    // none | se2 | se3
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.fixture << "/" << c.align; }

std::string Path(const std::string& relative) {
  return std::string(AVM_SOURCE_DIR) + "/" + relative;
}

std::string FixturePath(const Case& c, const char* which) {
  return std::string(AVM_TEST_DATA_DIR) + "/eval/" + c.fixture + "_" + which + ".txt";
}

// Runs the reference on a case and returns its "key value" lines; fails the test when the
// script exits non-zero.
std::map<std::string, std::string> RunReference(const Case& c, const std::string& align) {
  const std::string command =
      std::string("'") + AVM_REFERENCE_PYTHON + "' '" + Path("tests/reference/ate_reference.py") +
      "' --align " + align + " '" + FixturePath(c, "gt") + "' '" + FixturePath(c, "est") + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  EXPECT_NE(pipe, nullptr) << command;
  std::string output;
  if (pipe != nullptr) {
    std::array<char, 4096> buffer{};
    while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) {
      output += buffer.data();
    }
    EXPECT_EQ(pclose(pipe), 0) << command << "\n" << output;
  }
  std::map<std::string, std::string> values;
  std::istringstream lines(output);
  std::string line;
  while (std::getline(lines, line)) {
    const std::size_t space = line.find(' ');
    if (space != std::string::npos) {
      values[line.substr(0, space)] = line.substr(space + 1);
    }
  }
  return values;
}

AteResult RunCpp(const Case& c, const std::string& align) {
  AteOptions options;
  options.alignment.mode = parse_alignment_mode(align);
  return compute_ate(io::read_tum_trajectory(FixturePath(c, "gt")),
                    io::read_tum_trajectory(FixturePath(c, "est")), options);
}

class AteReference : public ::testing::TestWithParam<Case> {};

TEST_P(AteReference, CppAgreesWithTheNumpyReference) {
  const Case c = GetParam();
  const std::map<std::string, std::string> ref = RunReference(c, c.align);
  ASSERT_EQ(ref.count("rmse"), 1u) << "reference printed no result";
  const AteResult cpp = RunCpp(c, c.align);

  EXPECT_EQ(std::to_string(cpp.matched), ref.at("matched"));
  EXPECT_EQ(std::to_string(cpp.unmatched_ground_truth), ref.at("unmatched_ground_truth"));
  EXPECT_EQ(std::to_string(cpp.unmatched_estimate), ref.at("unmatched_estimate"));
  EXPECT_EQ(cpp.alignment.degenerate ? "1" : "0", ref.at("degenerate"));

  double worst = 0.0;
  const auto compare = [&](const char* key, double value) {
    const double expected = std::stod(ref.at(key));
    EXPECT_NEAR(value, expected, kToleranceM) << key;
    worst = std::max(worst, std::abs(value - expected));
  };
  compare("rmse", cpp.translation_m.rmse);
  compare("mean", cpp.translation_m.mean);
  compare("median", cpp.translation_m.median);
  compare("max", cpp.translation_m.max);

  std::istringstream matrix(ref.at("T_world_ref"));
  double worst_transform = 0.0;
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 4; ++col) {
      double expected = 0.0;
      ASSERT_TRUE(matrix >> expected) << "T_world_ref has fewer than 12 numbers";
      const double value = cpp.alignment.T_world_ref.matrix()(r, col);
      EXPECT_NEAR(value, expected, kToleranceM) << "T_world_ref(" << r << ", " << col << ")";
      worst_transform = std::max(worst_transform, std::abs(value - expected));
    }
  }
  RecordProperty("max_ate_difference_m", std::to_string(worst));
  std::printf(
      "%s/%s: ATE RMSE %.12f m (C++) vs %s (numpy); largest difference %.3g m in the "
      "statistics, %.3g in T_world_ref\n",
      c.fixture, c.align, cpp.translation_m.rmse, ref.at("rmse").c_str(), worst, worst_transform);
}

// The comparison can fail: the reference run with another alignment disagrees far beyond the
// tolerance.
TEST(AteReferenceSensitivity, DifferentDefinitionsDisagree) {
  const Case c{"garage_loop", "se3"};
  const double reference_se2 = std::stod(RunReference(c, "se2").at("rmse"));
  EXPECT_GT(std::abs(RunCpp(c, "se3").translation_m.rmse - reference_se2), 1e3 * kToleranceM);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, AteReference,
                         ::testing::Values(Case{"garage_loop", "se3"}, Case{"garage_loop", "se2"},
                                           Case{"garage_loop", "none"}, Case{"ramp_3d", "se3"},
                                           Case{"ramp_3d", "se2"}, Case{"ramp_3d", "none"},
                                           Case{"straight_drive", "se3"},
                                           Case{"straight_drive", "se2"}),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           return std::string(param_info.param.fixture) + "_" +
                                  param_info.param.align;
                         });

}  // namespace
}  // namespace avm::eval
