// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/event_source.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "avm/sdk/sdk.h"
#include "framework/runtime/offline_executor.h"
#include "runtime_test_support.h"

namespace avm::runtime {
namespace {

using ::testing::HasSubstr;
using testing::kMs;
using testing::kS;
using testing::LogCapture;
using testing::RecordingConsumer;
using testing::runtime_plugins;
using ::testing::ThrowsMessage;

plugin::PluginInstance source_plugin(const sdk::ParamSet& params = {}) {
  return runtime_plugins().create(AVM_FAMILY_SOURCE, "test_sensor_source", params);
}

std::vector<SensorEvent> pull_all(const EventSource& source) {
  std::vector<SensorEvent> events;
  for (SensorEvent e; source(&e);) {
    events.push_back(e);
  }
  return events;
}

TEST(SdkEventSource, DeepCopiesEveryEventOfASourcePlugin) {
  const plugin::PluginInstance plugin = source_plugin();
  const std::vector<SensorEvent> events =
      pull_all(sdk_event_source(plugin.client<sdk::Source, avm_source_table>()));
  // Every camera set keeps its own pixels after the plugin has reused its buffers: the
  // pattern encodes the frame and camera index.
  int64_t frame = 0;
  for (const SensorEvent& e : events) {
    if (e.sensor != Sensor::kCameras) {
      continue;
    }
    ASSERT_EQ(e.images.size(), 4u);
    for (size_t k = 0; k < 4; ++k) {
      EXPECT_EQ(e.images[k].width(), 8);
      EXPECT_EQ(e.images[k].format(), AVM_PIXEL_GRAY8);
      EXPECT_EQ(e.images[k].stamp_ns(), e.stamp_ns);
      // Pixel (row 2, column 3): frame · 17 + camera · 64 + 2 · 8 + 3 · 3.
      EXPECT_EQ(e.images[k].row(2)[3], static_cast<uint8_t>((frame * 17 + k * 64 + 25) & 0xFF))
          << "frame " << frame << " camera " << k;
    }
    ++frame;
  }
  EXPECT_EQ(frame, 101);
}

TEST(SdkEventSource, FailuresOfTheSourceCarryItsMessage) {
  static const auto failing_next = [](avm_instance*, avm_source_event*, avm_error* error) {
    sdk::write_error(error, "disk read failed at frame 3");
    return AVM_ERROR_RUNTIME;
  };
  avm_source_table table{};
  table.next = failing_next;
  const EventSource source = sdk_event_source(sdk::Source(nullptr, &table));
  SensorEvent e;
  EXPECT_THAT([&] { source(&e); },
              ThrowsMessage<sdk::Error>("source next: disk read failed at frame 3"));
}

// ---- the stream test_sensor_source produces ----

TEST(TestSensorSource, EmitsEachSensorAtItsRateInterleavedByTime) {
  const plugin::PluginInstance plugin = source_plugin();
  const auto client = plugin.client<sdk::Source, avm_source_table>();
  EXPECT_EQ(client.provided_sensors(),
            static_cast<uint32_t>(AVM_SENSOR_CAMERAS | AVM_SENSOR_IMU | AVM_SENSOR_WHEELS |
                                  AVM_SENSOR_GROUND_TRUTH));
  const std::vector<SensorEvent> events = pull_all(sdk_event_source(client));
  std::array<int64_t, kSensorCount> count{};
  for (const SensorEvent& e : events) {
    ++count[sensor_index(e.sensor)];
  }
  // 10 s from t0 = 1 s, both ends included.
  EXPECT_EQ(count, (std::array<int64_t, kSensorCount>{2001, 501, 101, 0, 101, 0}));
  EXPECT_TRUE(std::is_sorted(events.begin(), events.end(), dispatched_before))
      << "with no camera delay the source is already in dispatch order";
  for (size_t i = 0; i < events.size(); ++i) {
    if (events[i].sensor != Sensor::kCameras) {
      continue;
    }
    ASSERT_LT(i + 1, events.size());
    EXPECT_EQ(events[i + 1].sensor, Sensor::kGroundTruth) << "truth follows its image";
    EXPECT_EQ(events[i + 1].stamp_ns, events[i].stamp_ns);
  }
  EXPECT_EQ(events.back().stamp_ns, 11 * kS);
}

TEST(TestSensorSource, SamplesFollowTheConstantTurn) {
  const plugin::PluginInstance plugin = source_plugin();
  const std::vector<SensorEvent> events =
      pull_all(sdk_event_source(plugin.client<sdk::Source, avm_source_table>()));
  for (const SensorEvent& e : events) {
    const double t = 1e-9 * static_cast<double>(e.stamp_ns - kS);
    if (e.sensor == Sensor::kImu) {
      EXPECT_EQ(e.imu.gyro[2], 0.2);
      EXPECT_DOUBLE_EQ(e.imu.accel[1], 2.0 * 0.2);  // v·ω towards the centre (left)
      EXPECT_DOUBLE_EQ(e.imu.accel[2], 9.80665);
    } else if (e.sensor == Sensor::kWheels) {
      // Rear left rolls at v - ω·track/2 = 1.84 m/s: ticks = floor(1.84 t / (2π·0.3) · 4096).
      EXPECT_EQ(e.wheels.ticks[2],
                static_cast<int64_t>(std::floor(1.84 * t / (2 * M_PI * 0.3) * 4096)));
      if (t > 0.1) {
        EXPECT_GT(e.wheels.ticks[0], e.wheels.ticks[2]) << "front wheels roll further in a turn";
      }
    } else if (e.sensor == Sensor::kGroundTruth) {
      const double* p = e.ground_truth.pose.translation;
      EXPECT_NEAR(std::hypot(p[0], p[1] - 10.0), 10.0, 1e-9) << "on the 10 m circle";
      EXPECT_NEAR(2.0 * std::atan2(e.ground_truth.pose.rotation_xyzw[2],
                                   e.ground_truth.pose.rotation_xyzw[3]),
                  0.2 * t, 1e-12);
    }
  }
}

TEST(TestSensorSource, MissingAndDelayedSensors) {
  const plugin::PluginInstance plugin =
      source_plugin(sdk::ParamSet()
                        .set("provide_imu", sdk::ParamValue::Bool(false))
                        .set("wheels_start_s", sdk::ParamValue::Double(2.5)));
  const auto client = plugin.client<sdk::Source, avm_source_table>();
  EXPECT_EQ(client.provided_sensors() & AVM_SENSOR_IMU, 0u);
  const std::vector<SensorEvent> events = pull_all(sdk_event_source(client));
  int64_t first_wheels = -1;
  for (const SensorEvent& e : events) {
    EXPECT_NE(e.sensor, Sensor::kImu);
    if (e.sensor == Sensor::kWheels && first_wheels < 0) {
      first_wheels = e.stamp_ns;
    }
  }
  EXPECT_EQ(first_wheels, 3500 * kMs);
}

TEST(TestSensorSource, InjectedDuplicateStampsAreDroppedAndCounted) {
  LogCapture log;
  const plugin::PluginInstance plugin =
      source_plugin(sdk::ParamSet().set("duplicate_stamp_every", sdk::ParamValue::Int(10)));
  RecordingConsumer consumer;
  const RunSummary summary = OfflineExecutor().run(
      sdk_event_source(plugin.client<sdk::Source, avm_source_table>()), consumer);
  EXPECT_EQ(summary.counts[Sensor::kImu].read, 2001 + 200);
  EXPECT_EQ(summary.counts[Sensor::kImu].dropped_not_increasing, 200);
  EXPECT_EQ(summary.counts[Sensor::kWheels].dropped_not_increasing, 50);
  EXPECT_EQ(summary.counts[Sensor::kImu].dispatched, 2001);
  const std::vector<std::string> lines = log.lines();
  ASSERT_EQ(lines.size(), 250u) << "one line per dropped sample";
  EXPECT_EQ(lines[0], "imu: dropped sample at 1.045000000 s: not after the previous 1.045000000 s");
  EXPECT_EQ(lines[3],
            "wheels: dropped sample at 1.180000000 s: not after the previous "
            "1.180000000 s");
}

}  // namespace
}  // namespace avm::runtime
