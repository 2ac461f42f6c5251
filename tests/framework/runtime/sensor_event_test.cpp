// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/sensor_event.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "avm/sdk/status.h"
#include "runtime_test_support.h"

namespace avm::runtime {
namespace {

using ::testing::HasSubstr;
using testing::kS;
using testing::make_event;
using ::testing::ThrowsMessage;

TEST(SensorEvent, FixedOrderNamesAndKinds) {
  std::vector<std::string> names;
  names.reserve(kSensorCount);
  for (const Sensor s : kSensorOrder) {
    names.push_back(sensor_name(s));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"imu", "wheels", "cameras", "bev", "ground_truth",
                                             "truth_images"}));
  for (const Sensor s : kSensorOrder) {
    EXPECT_EQ(sensor_from_kind(sensor_kind(s)), s);
  }
  EXPECT_EQ(sensor_from_kind(AVM_SENSOR_IMU | AVM_SENSOR_WHEELS), std::nullopt);
  EXPECT_EQ(sensor_from_kind(0), std::nullopt);
}

TEST(SensorEvent, MaskNamesFollowTheFixedOrder) {
  EXPECT_EQ(sensor_mask_names(AVM_SENSOR_WHEELS | AVM_SENSOR_IMU), "imu, wheels");
  EXPECT_EQ(sensor_mask_names(AVM_SENSOR_CAMERAS | AVM_SENSOR_WHEELS), "wheels, cameras");
  EXPECT_EQ(sensor_mask_names(0), "none");
  EXPECT_EQ(sensor_mask_names(AVM_SENSOR_IMU | 0x40), "imu, 0x40");
}

TEST(SensorEvent, StampsAreFormattedByIntegerArithmetic) {
  EXPECT_EQ(format_stamp(1'000'000'000), "1.000000000");
  EXPECT_EQ(format_stamp(1'005'000'000), "1.005000000");
  EXPECT_EQ(format_stamp(9'007'199'254'740'993), "9007199.254740993");  // not a double
  EXPECT_EQ(format_stamp(-1), "-0.000000001");
}

TEST(SensorEvent, EqualStampsGoInTheFixedOrder) {
  const SensorEvent imu = make_event(Sensor::kImu, kS), cams = make_event(Sensor::kCameras, kS);
  EXPECT_TRUE(dispatched_before(imu, cams));
  EXPECT_FALSE(dispatched_before(cams, imu));
  EXPECT_TRUE(dispatched_before(cams, make_event(Sensor::kImu, kS + 1)));
  EXPECT_FALSE(dispatched_before(imu, imu));
}

TEST(SensorEvent, CopyIsDeepAndPacksStridedImages) {
  // Two 3×2 GRAY8 images with a stride of 5 bytes.
  std::vector<uint8_t> a(10), b(10);
  for (int i = 0; i < 10; ++i) {
    a[i] = static_cast<uint8_t>(i), b[i] = static_cast<uint8_t>(50 + i);
  }
  const avm_image_view views[2] = {{kS, 3, 2, 5, AVM_PIXEL_GRAY8, a.data()},
                                   {kS + 7, 3, 2, 5, AVM_PIXEL_GRAY8, b.data()}};
  avm_source_event view{};
  view.kind = AVM_SENSOR_CAMERAS;
  view.stamp_ns = kS;
  view.images = views;
  view.image_count = 2;
  SensorEvent event;
  copy_event(view, &event);
  std::memset(a.data(), 0xFF, a.size());  // the source reuses its buffers after next()

  ASSERT_EQ(event.sensor, Sensor::kCameras);
  ASSERT_EQ(event.images.size(), 2u);
  EXPECT_EQ(event.images[0].stride_bytes(), 3);
  EXPECT_EQ(std::vector<uint8_t>(event.images[0].row(1), event.images[0].row(1) + 3),
            (std::vector<uint8_t>{5, 6, 7}));
  EXPECT_EQ(event.images[1].row(0)[2], 52);
  EXPECT_EQ(event.images[1].stamp_ns(), kS + 7);

  // Copying again into the same event reuses its buffers.
  const uint8_t* buffer = event.images[0].row(0);
  copy_event(view, &event);
  EXPECT_EQ(event.images[0].row(0), buffer);
}

TEST(SensorEvent, CopiesMotionAndTruthPayloads) {
  const avm_imu_sample imu{2 * kS, {0.1, 0.2, 0.3}, {1, 2, 9.8}};
  avm_source_event view{};
  view.kind = AVM_SENSOR_IMU;
  view.stamp_ns = 2 * kS;
  view.imu = &imu;
  SensorEvent event;
  copy_event(view, &event);
  EXPECT_EQ(event.sensor, Sensor::kImu);
  EXPECT_EQ(event.imu.gyro[2], 0.3);

  const avm_wheel_sample wheels{3 * kS, {1, 2, 3, -4}, 0xF};
  view = avm_source_event{};
  view.kind = AVM_SENSOR_WHEELS;
  view.stamp_ns = 3 * kS;
  view.wheels = &wheels;
  copy_event(view, &event);
  EXPECT_EQ(event.sensor, Sensor::kWheels);
  EXPECT_EQ(event.wheels.ticks[3], -4);
}

TEST(SensorEvent, RejectsMalformedEventsNamingTheProblem) {
  avm_source_event view{};
  SensorEvent event;
  view.kind = static_cast<avm_sensor_kind>(AVM_SENSOR_IMU | AVM_SENSOR_WHEELS);
  EXPECT_THAT(
      [&] { copy_event(view, &event); },
      ThrowsMessage<sdk::Error>("source event: kind imu, wheels is not exactly one sensor"));
  view.kind = AVM_SENSOR_WHEELS;
  EXPECT_THAT([&] { copy_event(view, &event); },
              ThrowsMessage<sdk::Error>("source event: wheels event without its payload"));
  const avm_imu_sample imu{kS + 1, {}, {}};
  view.kind = AVM_SENSOR_IMU;
  view.stamp_ns = kS;
  view.imu = &imu;
  EXPECT_THAT([&] { copy_event(view, &event); },
              ThrowsMessage<sdk::Error>("source event: imu sample stamp 1.000000001 s differs "
                                        "from the event stamp 1.000000000 s"));
  const avm_image_view empty{kS, 0, 0, 0, AVM_PIXEL_GRAY8, nullptr};
  view = avm_source_event{};
  view.kind = AVM_SENSOR_CAMERAS;
  view.images = &empty;
  view.image_count = 1;
  EXPECT_THAT([&] { copy_event(view, &event); },
              ThrowsMessage<sdk::Error>(HasSubstr("source event: camera 0 image: empty image")));
}

}  // namespace
}  // namespace avm::runtime
