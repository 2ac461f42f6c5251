// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// For tests that run programs side by side (a run publishing, a subscriber receiving): a child
// process running a shell command, and the exact stamps of a TUM file.
#ifndef AVM_TESTS_SUPPORT_CHILD_PROCESS_H_
#define AVM_TESTS_SUPPORT_CHILD_PROCESS_H_

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace avm::testing {

// `command` through the shell (exec'd, so signals reach the program itself), with no standard
// input; killed when it is still running at destruction, so that a failed assertion leaves
// nothing behind.
class Child {
 public:
  explicit Child(const std::string& command) {
    const std::string line = "exec " + command + " </dev/null";
    pid_ = ::fork();
    if (pid_ == 0) {
      ::execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  void signal(int sig) const { ::kill(pid_, sig); }
  // The exit code, or -1 when it did not end within `timeout_s` (it is then killed) or ended by
  // a signal.
  int wait(double timeout_s) {
    using Clock = std::chrono::steady_clock;
    const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    int status = 0;
    while (Clock::now() < end) {
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return -1;
  }

 private:
  pid_t pid_ = -1;
};

// The stamps of a TUM file, exactly: "s.nnnnnnnnn" read as integer nanoseconds.
inline std::vector<int64_t> tum_stamps(const std::string& path) {
  std::vector<int64_t> stamps;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    const std::string stamp = line.substr(0, line.find(' '));
    const size_t dot = stamp.find('.');
    EXPECT_NE(dot, std::string::npos) << line;
    const std::string frac = stamp.substr(dot + 1);
    EXPECT_EQ(frac.size(), 9u) << line;
    stamps.push_back(std::stoll(stamp.substr(0, dot)) * 1000000000 + std::stoll(frac));
  }
  return stamps;
}

}  // namespace avm::testing

#endif  // AVM_TESTS_SUPPORT_CHILD_PROCESS_H_
