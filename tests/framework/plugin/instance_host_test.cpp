// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/plugin/instance_host.h"

#include <gtest/gtest.h>

#include <string>

#include "avm/sdk/camera_model.h"
#include "framework/plugin/plugin_registry.h"

namespace avm::plugin {
namespace {

const std::string kDir = AVM_TEST_PLUGIN_DIR;

PluginRegistry good_plugins() {
  DiscoveryOptions o;
  o.plugin_dirs = {kDir + "/good"};
  o.use_environment = o.use_executable_dir = o.use_install_prefix = false;
  o.probe_in_child = false;
  return PluginRegistry::discover(o);
}

// test_shifted_camera creates test_pinhole through the host and shifts u by offset_u.
TEST(InstanceHost, APluginComposesAnotherThroughCreateInstance) {
  const PluginRegistry registry = good_plugins();
  sdk::ParamSet params;
  params.set("inner_fx", sdk::ParamValue::Double(250.0));
  params.set("offset_u", sdk::ParamValue::Double(-4.0));
  const PluginInstance shifted =
      registry.create(AVM_FAMILY_CAMERA_MODEL, "test_shifted_camera", params);
  const auto model = shifted.client<sdk::CameraModel, avm_camera_model_table>();
  sdk::Vec2 uv{};
  ASSERT_TRUE(model.project({0.4, -0.2, 2.0}, &uv));
  EXPECT_DOUBLE_EQ(uv[0], 250.0 * 0.2 + 319.5 - 4.0);
  EXPECT_DOUBLE_EQ(uv[1], 400.0 * -0.1 + 239.5);
  sdk::Vec3 ray{};
  ASSERT_TRUE(model.unproject(uv, &ray));
  EXPECT_NEAR(ray[0] / ray[2], 0.2, 1e-12);
  EXPECT_EQ(model.image_size().width, 640);
}

TEST(InstanceHost, CompositionFailureNamesTheInnerPlugin) {
  const PluginRegistry registry = good_plugins();
  try {
    registry.create(AVM_FAMILY_CAMERA_MODEL, "test_shifted_camera",
                    sdk::ParamSet().set("inner", sdk::ParamValue::String("no_such_camera")));
    FAIL() << "expected an error";
  } catch (const sdk::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "camera_model 'test_shifted_camera' (" + kDir +
                  "/good/libtest_shifted_camera.so): create failed: "
                  "creating plugin 'no_such_camera': no camera_model plugin named "
                  "'no_such_camera' (available: test_pinhole, "
                  "test_shifted_camera)");
  }
}

TEST(InstanceHost, ACompositionCycleFailsInsteadOfRecursingForever) {
  const PluginRegistry registry = good_plugins();
  try {
    registry.create(AVM_FAMILY_CAMERA_MODEL, "test_shifted_camera",
                    sdk::ParamSet().set("inner", sdk::ParamValue::String("test_shifted_camera")));
    FAIL() << "expected an error";
  } catch (const sdk::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "camera_model 'test_shifted_camera' (" + kDir +
                  "/good/libtest_shifted_camera.so): create failed: creating plugin "
                  "'test_shifted_camera': composition cycle: test_shifted_camera -> "
                  "test_shifted_camera");
  }
}

TEST(InstanceHost, ServicesCarryTheClockAndTheInstanceName) {
  const PluginRegistry registry = good_plugins();
  InstanceHost host(&registry, "cameras.front", [] { return int64_t{1234}; }, {"test_pinhole"});
  const avm_host_services* s = host.services();
  EXPECT_EQ(s->struct_size, sizeof(avm_host_services));
  EXPECT_EQ(s->now_ns(s->context), 1234);
  EXPECT_EQ(host.instance_name(), "cameras.front");
}

}  // namespace
}  // namespace avm::plugin
