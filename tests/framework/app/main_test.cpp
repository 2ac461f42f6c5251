// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "command_runner.h"

namespace avm::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

TEST(Main, VersionNamesTheAbi) {
  const CommandResult r = run_avm_slam("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.out, StartsWith("avm-slam 0.1.0 (git "));
  EXPECT_THAT(r.out, HasSubstr("plugin ABI 0."));
}

TEST(Main, HelpListsTheSubcommandsAndExitCodes) {
  const CommandResult r = run_avm_slam("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.out, HasSubstr("plugins"));
  EXPECT_THAT(r.out, HasSubstr("run"));
  EXPECT_THAT(r.out, HasSubstr("Exit codes: 0 success, 1 runtime failure, 2 usage"));
}

TEST(Main, EverySubcommandHasHelp) {
  for (const char* sub : {"run", "plugins"}) {
    const CommandResult r = run_avm_slam(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_THAT(r.out, HasSubstr("Exit codes")) << sub;
  }
}

TEST(Main, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run_avm_slam("").exit_code, 2);                        // no subcommand
  EXPECT_EQ(run_avm_slam("fly").exit_code, 2);                     // unknown subcommand
  const CommandResult r = run_avm_slam("plugins --no-such-flag");  // unknown option
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--no-such-flag"));
  EXPECT_EQ(run_avm_slam("plugins --plugin-dir").exit_code, 2);  // missing value
}

TEST(Main, RunEndsWithTheStagesItLeftOut) {
  // The built-in demo, cut to its first second of data.
  const CommandResult r = run_avm_slam(
      "run --run-dir " + ::testing::TempDir() + "main_test_run" +
      " --set source.params.max_duration_s=1 --set source.params.difficulty_report=false");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("avm-slam run: every pipeline stage ran"));
}

}  // namespace
}  // namespace avm::testing
