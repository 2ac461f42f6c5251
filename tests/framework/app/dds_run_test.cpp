// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Poses over DDS across processes (issue 11, docs/dds.md): `avm-slam run` publishes on
// loopback (unicast peers, its own domain id per test) and a subscriber in another process —
// this test, or `avm-slam echo` — receives. The drive: tests/data/sim/sim_tracking.yaml cut to
// a few seconds, tracked and mapped.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "command_runner.h"
#include "tests/support/child_process.h"
#include "framework/dds/subscriber.h"

namespace avm::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kConfig = std::string(AVM_TEST_DATA_DIR) + "/sim/sim_tracking.yaml";

// `avm-slam run` on the short drive, publishing on `domain`, with extra `sets`.
std::string run_args(const std::string& dir, int domain, const std::string& sets) {
  return "run --config " + kConfig + " --plugin-dir " + AVM_PLUGIN_OUTPUT_DIR +
         " --threads 2 --run-dir " + dir +
         " --set source.params.max_duration_s=8 --set output.save_label_images_every=0"
         " --set output.dds.enabled=true --set output.dds.domain_id=" +
         std::to_string(domain) + " " + sets;
}

// `avm-slam <args>` as a child process, its output into `log`.
std::string avm_slam(const std::string& args, const std::string& log) {
  return std::string(AVM_SLAM_EXE) + " " + args + " >" + log + " 2>&1";
}

dds::SubscriberOptions subscriber_options(int domain) {
  dds::SubscriberOptions o;
  o.domain.domain_id = domain;
  return o;
}

TEST(DdsRun, ASubscriberInAnotherProcessGetsEveryPoseInOrder) {
  const int domain = 211;
  const std::string dir = ::testing::TempDir() + "dds_every_pose";
  dds::Subscriber subscriber(subscriber_options(domain));
  // The run waits for this subscriber before its first frame, so it misses nothing.
  Child run(avm_slam(run_args(dir, domain, "--set output.dds.wait_for_subscribers=1"),
                     dir + ".log"));
  std::vector<dds::Received> poses, odoms, tfs;
  std::optional<dds::StatusSample> finished;
  const auto end = Clock::now() + std::chrono::seconds(300);
  while (Clock::now() < end && !(finished && poses.size() >= finished->frames)) {
    for (dds::Received& r : subscriber.take(0.1)) {
      if (r.topic == dds::Topic::kPose) poses.push_back(r);
      if (r.topic == dds::Topic::kOdometry) odoms.push_back(r);
      if (r.topic == dds::Topic::kTf) tfs.push_back(r);
      if (r.topic == dds::Topic::kStatus && r.status.tracking_state == "finished") {
        finished = r.status;
      }
    }
  }
  ASSERT_EQ(run.wait(300), 0) << slurp(dir + ".log");
  ASSERT_TRUE(finished.has_value());
  const std::vector<int64_t> expected = tum_stamps(dir + "/trajectory.tum");
  ASSERT_GT(expected.size(), 50u);
  std::vector<int64_t> got;
  for (const dds::Received& p : poses) {
    got.push_back(p.stamp_ns);
    EXPECT_EQ(p.frame_id, "map");
  }
  EXPECT_EQ(got, expected);  // every frame's pose, in order, stamps equal as int64 ns
  EXPECT_EQ(finished->frames, expected.size());
  EXPECT_EQ(finished->dropped_samples, 0u);
  EXPECT_EQ(finished->refused_samples, 0u);
  EXPECT_TRUE(finished->initialized);
  EXPECT_EQ(finished->fusion_mode, "imu_wheel");
  EXPECT_GT(finished->submaps, 0u);
  ASSERT_EQ(odoms.size(), expected.size());
  ASSERT_EQ(tfs.size(), expected.size());
  for (size_t i = 0; i < odoms.size(); ++i) {
    EXPECT_EQ(odoms[i].stamp_ns, expected[i]);
    EXPECT_EQ(odoms[i].frame_id, "odom");
    EXPECT_EQ(odoms[i].child_frame_id, "base_link");
    // Every variance filled: the fusion mode's, or the documented large value, never 0.
    for (size_t k = 0; k < 6; ++k) {
      EXPECT_GT(odoms[i].pose_covariance[7 * k], 0.0);
      EXPECT_GT(odoms[i].twist_covariance[7 * k], 0.0);
    }
    EXPECT_LT(odoms[i].pose_covariance[0], 1.0);
    ASSERT_EQ(tfs[i].transforms.size(), 1u);
    EXPECT_EQ(tfs[i].transforms[0].child_frame_id, "odom");
  }
  // The odometry is trajectory.tum (T_odom_base) to the file's precision.
  std::ifstream tum(dir + "/trajectory.tum");
  std::string line;
  size_t i = 0;
  while (std::getline(tum, line) && i < odoms.size()) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string stamp;
    double x = 0, y = 0;
    s >> stamp >> x >> y;
    EXPECT_NEAR(odoms[i].position.x(), x, 1e-5);
    EXPECT_NEAR(odoms[i].position.y(), y, 1e-5);
    ++i;
  }
  // Moving: the twist is the fusion mode's, forward at walking pace or more.
  double max_speed = 0.0;
  for (const dds::Received& o : odoms) max_speed = std::max(max_speed, o.twist[0]);
  EXPECT_GT(max_speed, 1.0);
}

TEST(DdsRun, ALateJoinerGetsTheFinalStatusAndMapAtOnce) {
  const int domain = 212;
  const std::string dir = ::testing::TempDir() + "dds_late_joiner";
  fs::remove_all(dir);
  Child run(avm_slam(run_args(dir, domain, "--set output.dds.linger_s=20"), dir + ".log"));
  // summary.json is written after the last frame: from then on the run only lingers.
  const auto end = Clock::now() + std::chrono::seconds(300);
  while (Clock::now() < end && !fs::exists(dir + "/summary.json")) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(fs::exists(dir + "/summary.json")) << slurp(dir + ".log");
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last writes
  const auto joined = Clock::now();
  dds::Subscriber late(subscriber_options(domain));
  std::optional<dds::Received> status, map;
  while (Clock::now() < joined + std::chrono::seconds(10) && !(status && map)) {
    for (dds::Received& r : late.take(0.05)) {
      if (r.topic == dds::Topic::kStatus) status = r;
      if (r.topic == dds::Topic::kMap) map = r;
    }
  }
  const double waited = std::chrono::duration<double>(Clock::now() - joined).count();
  run.signal(SIGTERM);  // no need to linger the whole time
  run.wait(30);
  ASSERT_TRUE(status.has_value());
  ASSERT_TRUE(map.has_value());
  EXPECT_LT(waited, 5.0);  // discovery on loopback takes milliseconds; a guard, not a target
  EXPECT_EQ(status->status.tracking_state, "finished");
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir + "/summary.json"));
  EXPECT_EQ(status->status.keyframes, summary["mapping"]["keyframes"].get<uint32_t>());
  EXPECT_EQ(status->status.submaps, summary["mapping"]["submaps"].get<uint32_t>());
  EXPECT_EQ(map->frame_id, "map");
  EXPECT_GT(map->width, 1000u);
  EXPECT_EQ(map->data.size(), static_cast<size_t>(map->width) * dds::kCloudPointStep);
}

TEST(DdsRun, AStoppedSubscriberCostsThePipelineNothing) {
  const std::string quiet = ::testing::TempDir() + "dds_unobstructed";
  const std::string stopped = ::testing::TempDir() + "dds_stopped";
  const std::string longer = "--set source.params.max_duration_s=20 ";
  // Unobstructed: nobody subscribes.
  const CommandResult a = run_avm_slam(run_args(quiet, 213, longer));
  ASSERT_EQ(a.exit_code, 0) << a.err;

  Child echo(avm_slam("echo --domain 214 --quiet --rate-period 1", stopped + ".echo"));
  Child run(avm_slam(run_args(stopped, 214, longer + "--set output.dds.wait_for_subscribers=1"),
                     stopped + ".log"));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // matched, frames flowing
  echo.signal(SIGSTOP);
  std::this_thread::sleep_for(std::chrono::seconds(5));
  echo.signal(SIGCONT);
  ASSERT_EQ(run.wait(300), 0) << slurp(stopped + ".log");
  echo.signal(SIGINT);
  echo.wait(30);

  // The same outputs, byte for byte, as if nobody had subscribed.
  for (const char* file : {"trajectory.tum", "keyframes.csv", "tracking.csv", "map.avmmap",
                           "trajectory_map.tum", "summary.json"}) {
    EXPECT_EQ(slurp(quiet + "/" + file), slurp(stopped + "/" + file)) << file;
  }
  // The pipeline thread only ever queued: its longest enqueue stays below half of one blocked
  // reliable write (100 ms max blocking time, domain.h). Measured 0.018 ms when this test
  // landed; the bound leaves room for the OS preempting the thread on a loaded 2-core host
  // (31 ms seen in the latency benchmark during a build), never for a wait on a write.
  const nlohmann::json timing = nlohmann::json::parse(slurp(stopped + "/timing.json"));
  const nlohmann::json& d = timing["dds"];
  EXPECT_LT(d["max_enqueue_ms"].get<double>(), 50.0);
  EXPECT_EQ(d["frames"].get<int64_t>(),
            nlohmann::json::parse(slurp(stopped + "/summary.json"))["poses"].get<int64_t>());
  // Whatever did not reach the stopped subscriber is counted as dropped: it received every
  // pose but at most the samples dropped (none, on loopback, when this test landed: Cyclone
  // kept them for the reader until it woke up).
  const std::string echoed = slurp(stopped + ".echo");
  const size_t total = echoed.rfind("# total");
  ASSERT_NE(total, std::string::npos) << echoed;
  const size_t pose = echoed.find(" pose ", total);
  ASSERT_NE(pose, std::string::npos) << echoed;
  const int64_t received = std::stoll(echoed.substr(pose + 6));
  const int64_t frames = d["frames"].get<int64_t>();
  EXPECT_LE(received, frames) << echoed;
  EXPECT_GE(received, frames - d["dropped"].get<int64_t>()) << echoed;
}

}  // namespace
}  // namespace avm::testing
