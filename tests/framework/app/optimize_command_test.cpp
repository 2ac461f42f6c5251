// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "command_runner.h"

namespace avm::testing {
namespace {

using ::testing::HasSubstr;

const std::string kData = AVM_TEST_DATA_DIR "/posegraph/";

TEST(OptimizeCommand, HelpExplainsChi2InitAndOutput) {
  const CommandResult r = run_avm_slam("optimize --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.out, HasSubstr("e^T Omega e"));
  EXPECT_THAT(r.out, HasSubstr("chordal"));
  EXPECT_THAT(r.out, HasSubstr("--out"));
  EXPECT_THAT(r.out, HasSubstr("Exit codes"));
}

TEST(OptimizeCommand, SolvesAndWritesTheGraph) {
  const std::string out = ::testing::TempDir() + "avm_optimize_intel.g2o";
  const CommandResult r = run_avm_slam("optimize " + kData + "intel.g2o --json --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("init"), "vertices");
  EXPECT_NEAR(j.at("final_chi2").get<double>(), 45.0046958106, 1e-6);
  EXPECT_TRUE(j.at("converged").get<bool>());
  // The written graph starts at the optimum: solving it again changes nothing.
  const CommandResult again = run_avm_slam("optimize " + out + " --json");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NEAR(nlohmann::json::parse(again.out).at("initial_chi2").get<double>(), 45.0046958106,
              1e-6);
  std::remove(out.c_str());
}

TEST(OptimizeCommand, EdgeOnlyFileDefaultsToChordal) {
  const CommandResult r = run_avm_slam("optimize " + kData + "CSAIL.g2o");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("init:         chordal"));
  EXPECT_THAT(r.out, HasSubstr("final chi2:   40.555128"));
}

TEST(OptimizeCommand, MalformedFileExitsTwoNamingTheLine) {
  const std::string bad = ::testing::TempDir() + "avm_optimize_bad.g2o";
  std::ofstream(bad) << "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 x\n";
  const CommandResult r = run_avm_slam("optimize " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(bad + ":3: EDGE_SE2 value 11: 'x' is not a finite number"));
  EXPECT_EQ(run_avm_slam("optimize " + kData + "intel.g2o --init magic").exit_code, 2);
  std::remove(bad.c_str());
}

}  // namespace
}  // namespace avm::testing
