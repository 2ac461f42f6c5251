// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// `avm-slam echo [topic ...]`: subscribes to avm-slam's DDS topics (docs/dds.md) and prints
// every sample that arrives, one line each, with the receive rate per topic every
// --rate-period seconds and at the end. Status and map are transient-local: a late start still
// shows the current ones at once.
#ifndef AVM_FRAMEWORK_APP_ECHO_COMMAND_H_
#define AVM_FRAMEWORK_APP_ECHO_COMMAND_H_

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "framework/dds/subscriber.h"

namespace avm::app {

struct EchoOptions {
  std::vector<std::string> topics;  // short names; empty = all
  int domain_id = -1;
  std::string prefix = "avm_slam";
  std::vector<std::string> peers = {"127.0.0.1"};
  bool cyclone_config = false;  // discovery from $CYCLONEDDS_URI / multicast instead of peers
  int64_t count = 0;            // stop after this many samples; 0 = no limit
  double duration_s = 0.0;      // stop after this long; 0 = until interrupted
  double rate_period_s = 5.0;
  bool quiet = false;           // rates only
};

void add_echo_command(CLI::App& app, int* exit_code);
int run_echo_command(const EchoOptions& options);

// The line `avm-slam echo` prints for a sample.
std::string echo_line(const dds::Received& r);

}  // namespace avm::app

#endif  // AVM_FRAMEWORK_APP_ECHO_COMMAND_H_
