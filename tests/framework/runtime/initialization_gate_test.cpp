// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/initialization_gate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

#include "odometry_drive.h"
#include "runtime_test_support.h"

namespace avm::runtime {
namespace {

using testing::Dispatched;
using testing::drive;
using testing::DriveResult;
using ::testing::ElementsAre;
using ::testing::IsEmpty;
using testing::kMs;
using testing::kS;
using testing::LogCapture;
using testing::make_event;
using testing::runtime_plugins;
using ::testing::ThrowsMessage;

constexpr uint32_t kImuWheels = AVM_SENSOR_IMU | AVM_SENSOR_WHEELS;

TEST(InitializationGate, InitializesOnceEveryRequiredSensorHasDataAndLogsEachChangeOnce) {
  LogCapture log;
  InitializationGate gate("imu_wheel", kImuWheels);
  EXPECT_FALSE(gate.observe(make_event(Sensor::kCameras, kS)));
  EXPECT_FALSE(gate.observe(make_event(Sensor::kImu, kS)));
  EXPECT_FALSE(gate.observe(make_event(Sensor::kImu, kS + 5 * kMs)));
  EXPECT_FALSE(gate.observe(make_event(Sensor::kCameras, kS + 100 * kMs)));
  EXPECT_EQ(gate.missing_sensors(), static_cast<uint32_t>(AVM_SENSOR_WHEELS));
  EXPECT_TRUE(gate.observe(make_event(Sensor::kWheels, kS + 200 * kMs)));
  EXPECT_TRUE(gate.observe(make_event(Sensor::kImu, kS + 205 * kMs)));
  EXPECT_EQ(gate.initialized_at_ns(), kS + 200 * kMs);
  EXPECT_THAT(log.lines(),
              ElementsAre("initialization: fusion mode 'imu_wheel' waits for imu, wheels",
                          "initialization: fusion mode 'imu_wheel' waits for wheels",
                          "initialization: fusion mode 'imu_wheel' initialized at "
                          "t=1.200000000 s (needs imu, wheels)"));
  EXPECT_NO_THROW(gate.finish());
}

TEST(InitializationGate, TimesOutInDataTimeCountedFromTheFirstImage) {
  InitializationGate gate("imu_wheel", kImuWheels);
  gate.observe(make_event(Sensor::kImu, kS / 2));
  gate.observe(make_event(Sensor::kImu, 3 * kS));  // no image yet: no clock running
  gate.observe(make_event(Sensor::kCameras, 4 * kS));
  gate.observe(make_event(Sensor::kGroundTruth, 20 * kS));  // ignored, even for time
  gate.observe(make_event(Sensor::kImu, 9 * kS - 1));
  EXPECT_THAT([&] { gate.observe(make_event(Sensor::kImu, 9 * kS)); },
              ThrowsMessage<InitializationError>(
                  "initialization failed: fusion mode 'imu_wheel' needs imu, wheels; no data "
                  "from wheels by t=9.000000000 s (5.0 s of data time after the first image at "
                  "t=4.000000000 s)"));
}

TEST(InitializationGate, NamesEveryMissingSensorAndTheTimeoutAsConfigured) {
  InitializationGate gate("both", kImuWheels | AVM_SENSOR_CAMERAS, InitializationOptions{2.5});
  gate.observe(make_event(Sensor::kCameras, kS));
  EXPECT_THAT([&] { gate.observe(make_event(Sensor::kCameras, kS + 2500 * kMs)); },
              ThrowsMessage<InitializationError>(
                  "initialization failed: fusion mode 'both' needs imu, wheels, cameras; no "
                  "data from imu, wheels by t=3.500000000 s (2.5 s of data time after the "
                  "first image at t=1.000000000 s)"));
}

TEST(InitializationGate, FinishFailsWhenTheDataEndedFirst) {
  InitializationGate gate("wheel", AVM_SENSOR_WHEELS);
  EXPECT_THAT([&] { gate.finish(); },
              ThrowsMessage<InitializationError>("initialization failed: fusion mode 'wheel' "
                                                 "needs wheels; no data from wheels: the source "
                                                 "gave no data"));
  gate.observe(make_event(Sensor::kImu, 2 * kS));
  EXPECT_THAT([&] { gate.finish(); },
              ThrowsMessage<InitializationError>(
                  "initialization failed: fusion mode 'wheel' needs wheels; no data from wheels "
                  "by the end of the data at t=2.000000000 s"));
}

TEST(InitializationGate, RejectsGroundTruthAsARequirementAndBadOptions) {
  EXPECT_THAT([] { InitializationGate("cheat", AVM_SENSOR_IMU | AVM_SENSOR_GROUND_TRUTH); },
              ThrowsMessage<std::invalid_argument>(
                  "fusion mode 'cheat' requires ground_truth, which is not a pipeline input "
                  "(cameras, imu, wheels)"));
  EXPECT_THAT(validate(InitializationOptions{0.0}),
              ElementsAre("init.timeout_s: must be in (0, 3600], got 0"));
  EXPECT_THAT(validate(InitializationOptions{}), IsEmpty());
  EXPECT_THROW(InitializationGate("wheel", AVM_SENSOR_WHEELS, InitializationOptions{-1.0}),
               std::invalid_argument);
}

// ---- with the test plugins, loaded through plugin::PluginRegistry ----

TEST(InitializationWithPlugins, FusionModeDeclaresItsSensorsPerMode) {
  ASSERT_THAT(runtime_plugins().refused(), IsEmpty());
  const std::vector<std::pair<std::string, uint32_t>> modes = {
      {"wheel", AVM_SENSOR_WHEELS}, {"imu", AVM_SENSOR_IMU}, {"imu_wheel", kImuWheels}};
  for (const auto& [mode, mask] : modes) {
    const plugin::PluginInstance fusion =
        runtime_plugins().create(AVM_FAMILY_FUSION_MODE, "test_fusion_mode",
                                 sdk::ParamSet().set("mode", sdk::ParamValue::Enum(mode)));
    const auto client = fusion.client<sdk::FusionMode, avm_fusion_mode_table>();
    EXPECT_EQ(client.required_sensors(), mask) << mode;
  }
}

TEST(InitializationWithPlugins, WheelModeInitializesWithNoImuDataAtAll) {
  const DriveResult r =
      drive(sdk::ParamSet().set("provide_imu", sdk::ParamValue::Bool(false)), "wheel");
  EXPECT_EQ(r.summary.counts[Sensor::kImu].read, 0);
  EXPECT_EQ(r.initialized_at_ns, kS) << "the first wheel sample, at t0";
  EXPECT_EQ(r.predicted.size(), 101u) << "every image gets a pose";
}

TEST(InitializationWithPlugins, ImuWheelWaitsUntilBothQueuesHaveData) {
  LogCapture log;
  const DriveResult r =
      drive(sdk::ParamSet().set("wheels_start_s", sdk::ParamValue::Double(2.0)), "imu_wheel");
  // The first wheel sample is at t0 + 2 s = 3 s; IMU and images flowed since t0 = 1 s.
  const auto first_wheels =
      std::find_if(r.dispatched.begin(), r.dispatched.end(),
                   [](const Dispatched& d) { return d.sensor == Sensor::kWheels; });
  ASSERT_NE(first_wheels, r.dispatched.end());
  EXPECT_EQ(first_wheels->stamp_ns, 3 * kS);
  EXPECT_EQ(r.initialized_at_ns, 3 * kS);
  ASSERT_FALSE(r.predicted.empty());
  EXPECT_EQ(r.predicted.front().stamp_ns, 3 * kS) << "no pose before initialization";
  EXPECT_EQ(r.predicted.size(), 81u);  // images at 3.0, 3.1, ..., 11.0
  EXPECT_THAT(log.lines(), ElementsAre("initialization: fusion mode 'imu_wheel' waits for wheels",
                                       "initialization: fusion mode 'imu_wheel' initialized at "
                                       "t=3.000000000 s (needs imu, wheels)"));
}

TEST(InitializationWithPlugins, AMissingSensorFailsAfterExactlyTheTimeoutNamingIt) {
  std::vector<Dispatched> dispatched;
  EXPECT_THAT(
      [&] {
        drive(sdk::ParamSet().set("provide_wheels", sdk::ParamValue::Bool(false)), "imu_wheel", {},
              &dispatched);
      },
      ThrowsMessage<InitializationError>(
          "initialization failed: fusion mode 'imu_wheel' needs imu, wheels; no data from "
          "wheels by t=6.000000000 s (5.0 s of data time after the first image at "
          "t=1.000000000 s)"));
  ASSERT_FALSE(dispatched.empty());
  EXPECT_EQ(dispatched.back(), (Dispatched{Sensor::kImu, 6 * kS}))
      << "it fails on the first event at first image + 5 s, not later";
}

TEST(InitializationWithPlugins, TwoMissingSensorsAreBothNamed) {
  EXPECT_THAT(
      [&] {
        drive(sdk::ParamSet()
                  .set("provide_wheels", sdk::ParamValue::Bool(false))
                  .set("provide_imu", sdk::ParamValue::Bool(false)),
              "imu_wheel", InitializationOptions{1.0});
      },
      ThrowsMessage<InitializationError>(
          "initialization failed: fusion mode 'imu_wheel' needs imu, wheels; no data from imu, "
          "wheels by t=2.000000000 s (1.0 s of data time after the first image at "
          "t=1.000000000 s)"));
}

}  // namespace
}  // namespace avm::runtime
