// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The rig a plugin is given at create (avm_create_args::rig, API minor 3): the view round trip
// and PluginContext's copy.
#include "avm/sdk/rig.h"

#include <gtest/gtest.h>

#include <cstddef>

#include "avm/sdk/plugin.h"

namespace avm::sdk {
namespace {

Rig two_camera_rig() {
  Rig rig;
  rig.name = "test_vehicle";
  for (const char* name : {"front", "rear"}) {
    RigCamera c;
    c.name = name;
    c.model = "kannala_brandt";
    c.model_params.set("fx", ParamValue::Double(400.5)).set("width", ParamValue::Int(1280));
    c.width = 1280;
    c.height = 960;
    c.T_base_cam = avm_pose{{3.6, 0.0, 0.7}, {-0.5, 0.5, -0.5, 0.5}};
    c.time_offset_s = 0.002;
    rig.cameras.push_back(c);
  }
  rig.bev = BevGeometry{1354, 1632, 0.010524, {676.5, 815.5}};
  rig.imu = RigImu{avm_pose{{1.0, 0.0, 0.3}, {0, 0, 0, 1}}, -0.001};
  return rig;
}

TEST(SdkRig, ViewRoundTripKeepsEveryField) {
  const Rig rig = two_camera_rig();
  const Rig back = Rig::FromView(*rig.view());
  EXPECT_EQ(back.name, "test_vehicle");
  ASSERT_EQ(back.cameras.size(), 2u);
  EXPECT_EQ(back.cameras[1].name, "rear");
  EXPECT_EQ(back.cameras[1].model, "kannala_brandt");
  ASSERT_EQ(back.cameras[1].model_params.size(), 2u);
  EXPECT_EQ(back.cameras[1].model_params.name(0), "fx");
  EXPECT_DOUBLE_EQ(back.cameras[1].model_params.value(0).view().double_value, 400.5);
  EXPECT_EQ(back.cameras[0].height, 960);
  EXPECT_DOUBLE_EQ(back.cameras[0].T_base_cam.translation[0], 3.6);
  EXPECT_DOUBLE_EQ(back.cameras[0].T_base_cam.rotation_xyzw[3], 0.5);
  EXPECT_DOUBLE_EQ(back.cameras[0].time_offset_s, 0.002);
  EXPECT_EQ(back.bev.height_px, 1632);
  EXPECT_DOUBLE_EQ(back.bev.base_link_px[1], 815.5);
  ASSERT_TRUE(back.imu.has_value());
  EXPECT_DOUBLE_EQ(back.imu->time_offset_s, -0.001);
  EXPECT_FALSE(back.wheels.has_value());
  EXPECT_EQ(back.find_camera("rear"), 1);
  EXPECT_EQ(back.find_camera("left"), -1);
}

TEST(SdkRig, BevGeometryFollowsDesignSection5) {
  const BevGeometry bev{1354, 1632, 0.010524, {676.5, 815.5}};
  // base_link, one metre forward (up in the image), one metre left (left in the image).
  EXPECT_DOUBLE_EQ(bev.pixel_from_base(0.0, 0.0)[0], 676.5);
  EXPECT_NEAR(bev.pixel_from_base(1.0, 0.0)[1], 815.5 - 1.0 / 0.010524, 1e-9);
  EXPECT_NEAR(bev.pixel_from_base(0.0, 1.0)[0], 676.5 - 1.0 / 0.010524, 1e-9);
  const auto xy = bev.base_from_pixel(100.0, 200.0);
  const auto uv = bev.pixel_from_base(xy[0], xy[1]);
  EXPECT_NEAR(uv[0], 100.0, 1e-9);
  EXPECT_NEAR(uv[1], 200.0, 1e-9);
}

TEST(SdkRig, ContextCopiesTheRigAndOutlivesTheView) {
  avm_param_set no_params{};
  avm_create_args args{};
  args.struct_size = sizeof args;
  args.api_minor = AVM_ABI_MINOR;
  args.params = &no_params;
  args.thread_budget = 1;
  std::vector<ParamSpec> specs;
  std::optional<PluginContext> context;
  {
    const Rig rig = two_camera_rig();
    args.rig = rig.view();
    context.emplace(&args, &specs);
  }
  ASSERT_NE(context->rig(), nullptr);
  EXPECT_EQ(context->rig()->cameras[0].name, "front");
  EXPECT_EQ(context->rig()->bev.width_px, 1354);
}

TEST(SdkRig, NoRigFromAHostWithoutOneOrOfAnOlderMinor) {
  avm_param_set no_params{};
  avm_create_args args{};
  args.struct_size = sizeof args;
  args.params = &no_params;
  std::vector<ParamSpec> specs;
  EXPECT_EQ(PluginContext(&args, &specs).rig(), nullptr);
  const Rig rig = two_camera_rig();
  args.rig = rig.view();
  args.struct_size = offsetof(avm_create_args, rig);  // a minor-2 host's struct
  EXPECT_EQ(PluginContext(&args, &specs).rig(), nullptr);
}

}  // namespace
}  // namespace avm::sdk
