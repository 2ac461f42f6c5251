// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Runs the avm-slam executable with arguments, no standard input, and captures its exit code,
// standard output and standard error.
#ifndef AVM_TESTS_FRAMEWORK_APP_COMMAND_RUNNER_H_
#define AVM_TESTS_FRAMEWORK_APP_COMMAND_RUNNER_H_

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace avm::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `args` is appended to the executable verbatim (the caller quotes).
inline CommandResult run_avm_slam(const std::string& args, const std::string& env = "") {
  // Unique per process and call: CTest runs tests in parallel processes.
  static int calls = 0;
  const std::string stem = ::testing::TempDir() + "avm_cli_" + std::to_string(::getpid()) + "_" +
                           std::to_string(calls++);
  const std::string out = stem + ".out", err = stem + ".err";
  const std::string command = env + (env.empty() ? "" : " ") + AVM_SLAM_EXE + " " + args +
                              " </dev/null >" + out + " 2>" + err;
  const int status = std::system(command.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

}  // namespace avm::testing

#endif  // AVM_TESTS_FRAMEWORK_APP_COMMAND_RUNNER_H_
