// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// A second DDS implementation receives avm-slam's poses: `avm-slam run` publishes with Cyclone
// DDS (unicast peers on loopback, DESIGN.md §7) and avm_fastdds_pose_subscriber, built on
// eProsima Fast DDS from the same IDL (fastdds_pose_subscriber.cpp), prints the stamp of every
// geometry_msgs/PoseStamped it takes from rt/avm_slam/pose. The drive:
// tests/data/sim/sim_tracking.yaml cut to a few seconds, as in dds_run_test.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/framework/app/command_runner.h"
#include "tests/support/child_process.h"

namespace avm::testing {
namespace {

namespace fs = std::filesystem;

// The subscriber's output: one int64 stamp [ns] a line.
std::vector<int64_t> printed_stamps(const std::string& path) {
  std::vector<int64_t> stamps;
  std::ifstream in(path);
  int64_t stamp = 0;
  while (in >> stamp) {
    stamps.push_back(stamp);
  }
  EXPECT_TRUE(in.eof()) << path << ": a line that is not an integer";
  return stamps;
}

TEST(FastDdsInterop, AFastDdsSubscriberGetsEveryPoseInOrder) {
  const int domain = 221;
  const std::string dir = ::testing::TempDir() + "fastdds_interop";
  fs::remove_all(dir);
  // Started first: the run waits for it before its first frame, so it misses nothing. No sample
  // limit: it is stopped once the run has ended.
  Child subscriber(std::string(AVM_FASTDDS_POSE_SUBSCRIBER) + " " + std::to_string(domain) +
                   " 0 300 >" + dir + ".stamps 2>" + dir + ".subscriber.log");
  Child run(std::string(AVM_SLAM_EXE) + " run --config " + AVM_TEST_DATA_DIR +
            "/sim/sim_tracking.yaml --plugin-dir " + AVM_PLUGIN_OUTPUT_DIR +
            " --threads 2 --run-dir " + dir +
            " --set source.params.max_duration_s=8 --set output.save_label_images_every=0"
            " --set output.dds.enabled=true --set output.dds.domain_id=" +
            std::to_string(domain) + " --set output.dds.wait_for_subscribers=1 >" + dir +
            ".log 2>&1");
  ASSERT_EQ(run.wait(300), 0) << slurp(dir + ".log");
  EXPECT_THAT(slurp(dir + ".log"), ::testing::HasSubstr("1 subscriber(s) matched"));
  // Cyclone deletes a reliable writer once every reader has acknowledged all it wrote (lingering
  // up to 1 s for that): the subscriber holds every pose it will get. On SIGINT it prints them
  // and exits.
  subscriber.signal(SIGINT);
  ASSERT_EQ(subscriber.wait(30), 0) << slurp(dir + ".subscriber.log");
  const std::vector<int64_t> expected = tum_stamps(dir + "/trajectory.tum");
  ASSERT_GT(expected.size(), 50u);
  EXPECT_EQ(printed_stamps(dir + ".stamps"), expected);  // every frame's pose, in order
}

}  // namespace
}  // namespace avm::testing
