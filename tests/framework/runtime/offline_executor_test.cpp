// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/offline_executor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "odometry_drive.h"
#include "runtime_test_support.h"

namespace avm::runtime {
namespace {

using testing::Dispatched;
using testing::drive;
using testing::DriveResult;
using ::testing::ElementsAre;
using testing::kMs;
using testing::kS;
using testing::LogCapture;
using testing::make_event;
using testing::RecordingConsumer;
using testing::runtime_plugins;
using ::testing::ThrowsMessage;
using testing::vector_source;

// IMU at 200 Hz in time, wheels at 50 Hz arriving in pairs 30 ms late, camera sets at 10 Hz
// arriving 60 ms late followed by their ground truth, with equal stamps across all sensors
// at every 100 ms. Returns the arrival order.
std::vector<SensorEvent> rough_stream() {
  std::vector<SensorEvent> arrival;
  std::vector<SensorEvent> wheels_late, cameras_late;
  for (int64_t t = kS; t <= 2 * kS; t += 5 * kMs) {
    arrival.push_back(make_event(Sensor::kImu, t));
    if ((t - kS) % (20 * kMs) == 0) {
      wheels_late.push_back(make_event(Sensor::kWheels, t));
    }
    if ((t - kS) % (100 * kMs) == 0) {
      cameras_late.push_back(make_event(Sensor::kCameras, t, 7));
    }
    // Release what is old enough by now.
    while (wheels_late.size() >= 2 && t - wheels_late.front().stamp_ns >= 30 * kMs) {
      arrival.insert(arrival.end(), wheels_late.begin(), wheels_late.begin() + 2);
      wheels_late.erase(wheels_late.begin(), wheels_late.begin() + 2);
    }
    if (!cameras_late.empty() && t - cameras_late.front().stamp_ns >= 60 * kMs) {
      arrival.push_back(cameras_late.front());
      arrival.push_back(make_event(Sensor::kGroundTruth, cameras_late.front().stamp_ns));
      cameras_late.erase(cameras_late.begin());
    }
  }
  arrival.insert(arrival.end(), wheels_late.begin(), wheels_late.end());
  for (const auto& c : cameras_late) {
    arrival.push_back(c);
    arrival.push_back(make_event(Sensor::kGroundTruth, c.stamp_ns));
  }
  return arrival;
}

TEST(OfflineExecutor, DispatchesARoughlyInterleavedStreamInGlobalOrder) {
  const std::vector<SensorEvent> arrival = rough_stream();
  std::vector<SensorEvent> expected = arrival;
  std::stable_sort(expected.begin(), expected.end(), dispatched_before);
  ASSERT_FALSE(std::is_sorted(arrival.begin(), arrival.end(), dispatched_before));

  RecordingConsumer consumer;
  const RunSummary summary = OfflineExecutor().run(vector_source(arrival), consumer);
  ASSERT_EQ(consumer.order.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(consumer.order[i], (Dispatched{expected[i].sensor, expected[i].stamp_ns})) << i;
  }
  // At t = 1.5 s all four sensors share the stamp.
  const auto at = std::find(consumer.order.begin(), consumer.order.end(),
                            Dispatched{Sensor::kImu, kS + 500 * kMs});
  ASSERT_LE(at + 4, consumer.order.end());
  EXPECT_EQ(std::vector<Dispatched>(at, at + 4),
            (std::vector<Dispatched>{{Sensor::kImu, kS + 500 * kMs},
                                     {Sensor::kWheels, kS + 500 * kMs},
                                     {Sensor::kCameras, kS + 500 * kMs},
                                     {Sensor::kGroundTruth, kS + 500 * kMs}}));
  EXPECT_EQ(summary.counts[Sensor::kImu].dispatched, 201);
  EXPECT_EQ(summary.counts[Sensor::kWheels].dispatched, 51);
  EXPECT_EQ(summary.counts[Sensor::kCameras].dispatched, 11);
  EXPECT_EQ(summary.counts[Sensor::kGroundTruth].dispatched, 11);
  for (const auto& c : summary.counts.per_sensor) {
    EXPECT_EQ(c.dropped(), 0);
  }
  EXPECT_EQ(summary.first_stamp_ns, kS);
  EXPECT_EQ(summary.last_stamp_ns, 2 * kS);
}

TEST(OfflineExecutor, ATooSmallWindowDropsTheLateEventsAndCountsThem) {
  LogCapture log;
  RecordingConsumer consumer;
  // Cameras arrive 60 ms late: a 50 ms window cannot put them in order.
  const RunSummary summary =
      OfflineExecutor(ReorderOptions{50 * kMs, false}).run(vector_source(rough_stream()), consumer);
  EXPECT_EQ(summary.counts[Sensor::kCameras].dropped_late, 10) << "all but the last one";
  EXPECT_EQ(summary.counts[Sensor::kCameras].dispatched, 1);
  EXPECT_EQ(summary.counts[Sensor::kWheels].dropped(), 0) << "30 ms late: within the window";
  EXPECT_TRUE(std::is_sorted(
      consumer.order.begin(), consumer.order.end(), [](const Dispatched& a, const Dispatched& b) {
        return a.stamp_ns < b.stamp_ns ||
               (a.stamp_ns == b.stamp_ns && sensor_index(a.sensor) < sensor_index(b.sensor));
      }));
  ASSERT_FALSE(log.lines().empty());
  EXPECT_EQ(log.lines().front(),
            "cameras: dropped sample at 1.000000000 s: arrived after imu at 1.005000000 s had "
            "been dispatched (reorder window 0.050000000 s)");
}

TEST(OfflineExecutor, SetsTheDataClockToTheStampBeingDispatched) {
  DataClock clock;
  RecordingConsumer consumer;
  std::vector<int64_t> seen;
  consumer.on_event = [&](const SensorEvent&) { seen.push_back(clock.now_ns()); };
  OfflineExecutor({}, &clock).run(vector_source(rough_stream()), consumer);
  ASSERT_EQ(seen.size(), consumer.order.size());
  for (size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i], consumer.order[i].stamp_ns);
  }
}

TEST(OfflineExecutor, StrictStampsStopTheRun) {
  std::vector<SensorEvent> events = {make_event(Sensor::kImu, kS + 5 * kMs),
                                     make_event(Sensor::kImu, kS)};
  RecordingConsumer consumer;
  EXPECT_THAT(
      [&] {
        OfflineExecutor(ReorderOptions{100 * kMs, true}).run(vector_source(events), consumer);
      },
      ThrowsMessage<StampOrderError>(
          "imu: dropped sample at 1.000000000 s: not after the previous 1.005000000 s"));
}

TEST(OfflineExecutor, ConsumerExceptionsPropagate) {
  RecordingConsumer consumer;
  consumer.on_event = [](const SensorEvent& e) {
    if (e.sensor == Sensor::kCameras) {
      throw std::runtime_error("consumer refuses");
    }
  };
  EXPECT_THAT([&] { OfflineExecutor().run(vector_source(rough_stream()), consumer); },
              ThrowsMessage<std::runtime_error>("consumer refuses"));
}

// ---- with test_sensor_source ----

sdk::ParamSet rough_plugin_params() {
  return sdk::ParamSet()
      .set("camera_delay_s", sdk::ParamValue::Double(0.06))
      .set("duplicate_stamp_every", sdk::ParamValue::Int(7));
}

TEST(OfflineExecutorWithPlugins, TwoRunsDispatchIdenticalSequences) {
  const LogCapture log;  // the injected duplicates log one line each
  std::vector<std::vector<std::string>> runs;
  std::vector<RunCounts> counts;
  for (int run = 0; run < 2; ++run) {
    const plugin::PluginInstance source =
        runtime_plugins().create(AVM_FAMILY_SOURCE, "test_sensor_source", rough_plugin_params());
    RecordingConsumer consumer;
    counts.push_back(
        OfflineExecutor()
            .run(sdk_event_source(source.client<sdk::Source, avm_source_table>()), consumer)
            .counts);
    runs.push_back(consumer.bytes);
  }
  ASSERT_EQ(runs[0].size(), 2001u + 501u + 101u + 101u);
  EXPECT_TRUE(runs[0] == runs[1]) << "the dispatched sequences differ";
  EXPECT_EQ(counts[0], counts[1]);
  EXPECT_EQ(counts[0][Sensor::kImu].dropped_not_increasing, 2001 / 7);
  EXPECT_EQ(counts[0][Sensor::kWheels].dropped_not_increasing, 501 / 7);
  EXPECT_EQ(counts[0][Sensor::kCameras].dropped(), 0) << "60 ms late is within 0.1 s";
}

struct DriftStats {
  double max_position_m = 0.0;
  double max_yaw_rad = 0.0;
  double final_position_m = 0.0;
  size_t poses = 0;
};

double yaw_of(const avm_pose& p) {
  const double* q = p.rotation_xyzw;
  return std::atan2(2.0 * (q[3] * q[2] + q[0] * q[1]), 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]));
}

// Compares predicted T_odom_base with T_world_base at the same stamps after aligning odom to
// world at the first prediction (SE(2)).
DriftStats drift(const DriveResult& r) {
  DriftStats s;
  size_t j = 0;
  bool aligned = false;
  double c = 1, sn = 0, tx = 0, ty = 0, dyaw = 0;
  for (const avm_stamped_pose& p : r.predicted) {
    while (j < r.truth.size() && r.truth[j].stamp_ns < p.stamp_ns) {
      ++j;
    }
    if (j == r.truth.size() || r.truth[j].stamp_ns != p.stamp_ns) {
      ADD_FAILURE() << "no ground truth at " << format_stamp(p.stamp_ns);
      continue;
    }
    const avm_pose& g = r.truth[j].pose;
    if (!aligned) {  // T_world_odom = T_world_base · T_odom_base⁻¹
      dyaw = yaw_of(g) - yaw_of(p.pose);
      c = std::cos(dyaw), sn = std::sin(dyaw);
      tx = g.translation[0] - (c * p.pose.translation[0] - sn * p.pose.translation[1]);
      ty = g.translation[1] - (sn * p.pose.translation[0] + c * p.pose.translation[1]);
      aligned = true;
    }
    const double x = c * p.pose.translation[0] - sn * p.pose.translation[1] + tx;
    const double y = sn * p.pose.translation[0] + c * p.pose.translation[1] + ty;
    const double e = std::hypot(x - g.translation[0], y - g.translation[1]);
    const double yaw_error = std::remainder(yaw_of(p.pose) + dyaw - yaw_of(g), 2.0 * M_PI);
    s.max_position_m = std::max(s.max_position_m, e);
    s.max_yaw_rad = std::max(s.max_yaw_rad, std::fabs(yaw_error));
    s.final_position_m = e;
    ++s.poses;
  }
  return s;
}

TEST(OfflineExecutorWithPlugins, DeadReckoningFollowsTheGroundTruthInEveryMode) {
  // 10 s at 2 m/s and 0.2 rad/s: 20 m along a 10 m radius circle, 115° of turn.
  struct Case {
    std::string mode;
    double max_position_m;
    double max_yaw_rad;
  };
  for (const Case& c :
       {Case{"wheel", 0.002, 1e-3}, Case{"imu", 1e-6, 1e-9}, Case{"imu_wheel", 0.002, 1e-9}}) {
    const LogCapture log;  // the injected duplicates log one line each
    const DriveResult r = drive(rough_plugin_params(), c.mode);
    const DriftStats s = drift(r);
    std::printf(
        "dead reckoning %-9s over %zu images: max position error %.6f m, final %.6f m, "
        "max yaw error %.3g rad\n",
        c.mode.c_str(), s.poses, s.max_position_m, s.final_position_m, s.max_yaw_rad);
    EXPECT_EQ(s.poses, 101u) << c.mode;
    EXPECT_LT(s.max_position_m, c.max_position_m) << c.mode;
    EXPECT_LT(s.max_yaw_rad, c.max_yaw_rad) << c.mode;
  }
}

TEST(OfflineExecutorWithPlugins, AWrongWheelRadiusShowsAsDrift) {
  // The bound above is not vacuous: a 1 % radius error gives ~0.2 m over 20 m.
  DataClock clock;
  const plugin::PluginInstance source =
      runtime_plugins().create(AVM_FAMILY_SOURCE, "test_sensor_source", {});
  const plugin::PluginInstance fusion =
      runtime_plugins().create(AVM_FAMILY_FUSION_MODE, "test_fusion_mode",
                               sdk::ParamSet()
                                   .set("mode", sdk::ParamValue::Enum("wheel"))
                                   .set("wheel_radius_m", sdk::ParamValue::Double(0.303)));
  const auto fusion_client = fusion.client<sdk::FusionMode, avm_fusion_mode_table>();
  InitializationGate gate("wheel", fusion_client.required_sensors());
  testing::OdometryConsumer consumer(fusion_client, &gate);
  OfflineExecutor({}, &clock)
      .run(sdk_event_source(source.client<sdk::Source, avm_source_table>()), consumer);
  DriveResult r;
  r.predicted = consumer.predicted;
  r.truth = consumer.truth;
  const DriftStats s = drift(r);
  std::printf("dead reckoning wheel with a 1 %% radius error: final position error %.3f m\n",
              s.final_position_m);
  EXPECT_GT(s.final_position_m, 0.1);
}

}  // namespace
}  // namespace avm::runtime
