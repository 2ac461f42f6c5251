// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/rig/rig.h"

#include <gtest/gtest.h>

namespace avm::rig {
namespace {

TEST(Rig, FindsCamerasByName) {
  Rig rig;
  rig.cameras.resize(2);
  rig.cameras[0].name = "front";
  rig.cameras[1].name = "rear";
  ASSERT_NE(rig.find_camera("rear"), nullptr);
  EXPECT_EQ(rig.find_camera("rear"), &rig.cameras[1]);
  EXPECT_EQ(rig.find_camera("left"), nullptr);
  EXPECT_EQ(rig.cameras[0].optical_frame(), "front_optical");
  EXPECT_FALSE(rig.imu.has_value());
  EXPECT_FALSE(rig.wheels.has_value());
}

}  // namespace
}  // namespace avm::rig
