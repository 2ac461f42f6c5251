// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/plugin/plugin_registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <string>
#include <vector>

#include "avm/sdk/camera_model.h"
#include "tests/support/sanitizers.h"

namespace avm::plugin {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::string kDir = AVM_TEST_PLUGIN_DIR;

DiscoveryOptions only(std::vector<std::string> dirs, bool probe = true) {
  DiscoveryOptions o;
  o.plugin_dirs = std::move(dirs);
  o.use_environment = false;
  o.use_executable_dir = false;
  o.use_install_prefix = false;
  o.probe_in_child = probe;
  return o;
}

std::vector<std::string> names(const PluginRegistry& r) {
  std::vector<std::string> out;
  for (const auto& p : r.plugins()) out.push_back(p.info().name);
  return out;
}

std::vector<std::string> refusals(const PluginRegistry& r) {
  std::vector<std::string> out;
  for (const auto& x : r.refused()) out.push_back(x.message());
  return out;
}

std::vector<std::string> expected_broken_refusals() {
  const std::string d = kDir + "/broken";
  return {
      d + "/libtest_broken_abi2_only.so: built for plugin ABI 2; this host speaks 0",
      d + "/libtest_broken_missing_query.so: no avm_plugin_query_v0 symbol (not an avm-slam "
          "plugin, or built without AVM_REGISTER_PLUGIN)",
      d + "/libtest_broken_small_table.so: camera_model table: struct size " +
          std::to_string(offsetof(avm_camera_model_table, unproject)) + " < " +
          std::to_string(sizeof(avm_camera_model_table)) + " required by API 0.1",
      d + "/libtest_broken_unknown_family.so: unknown plugin family 42 (this host knows "
          "camera_model, stitcher, flare_remover, segmenter, fusion_mode, matcher, "
          "loop_detector, source)",
      d + "/libtest_broken_unresolved.so: unresolved symbol avm_test_symbol_nobody_defines",
      d + "/libtest_dup_b.so: duplicate camera_model plugin name 'dup_camera' in " + d +
          " (also provided by " + d + "/libtest_dup_a.so)",
      d + "/libtext_file.so: not a shared object for this machine (not an ELF file)",
  };
}

TEST(PluginRegistry, RefusesEachBrokenLibraryWithItsReasonAndKeepsTheGoodOnes) {
  for (const bool probe : {true, false}) {
    SCOPED_TRACE(probe ? "probed in a child" : "loaded in process");
    const PluginRegistry r = PluginRegistry::discover(only({kDir + "/broken"}, probe));
    EXPECT_THAT(names(r), ElementsAre("dup_camera", "survivor_camera", "throwing_camera"));
    EXPECT_EQ(refusals(r), expected_broken_refusals());
  }
}

TEST(PluginRegistry, SurvivesLibrariesThatCrashInsideDlopen) {
  AVM_SKIP_UNDER_ASAN("it intercepts dlopen and SIGSEGV");
  const PluginRegistry r = PluginRegistry::discover(only({kDir + "/crashing"}));
  EXPECT_THAT(names(r), ElementsAre("survivor_camera"));
  EXPECT_THAT(refusals(r),
              ElementsAre(kDir + "/crashing/libtest_static_segfault.so: crashed during load "
                                 "(SIGSEGV)",
                          kDir + "/crashing/libtest_static_throw.so: exception thrown during "
                                 "load (a static initializer?): static initializer throws"));
}

TEST(PluginRegistry, CheckCreateReportsAThrowingConstructor) {
  DiscoveryOptions o = only({kDir + "/broken"});
  o.check_create = true;
  const PluginRegistry r = PluginRegistry::discover(o);
  EXPECT_THAT(names(r), ElementsAre("dup_camera", "survivor_camera"));
  EXPECT_THAT(refusals(r),
              ::testing::Contains(kDir + "/broken/libtest_throwing_ctor.so: exception inside the "
                                         "plugin during create: constructor refuses: no "
                                         "calibration for this camera"));
}

TEST(PluginRegistry, EarlierDirectoryShadowsALaterOne) {
  const PluginRegistry r = PluginRegistry::discover(only({kDir + "/shadow", kDir + "/good"}));
  ASSERT_NE(r.find(AVM_FAMILY_CAMERA_MODEL, "test_pinhole"), nullptr);
  EXPECT_EQ(r.find(AVM_FAMILY_CAMERA_MODEL, "test_pinhole")->path(),
            kDir + "/shadow/libtest_shadow_pinhole.so");
  ASSERT_EQ(r.shadowed().size(), 1u);
  EXPECT_EQ(r.shadowed()[0].message(),
            kDir + "/good/libtest_pinhole.so: camera_model plugin 'test_pinhole' is shadowed by " +
                kDir + "/shadow/libtest_shadow_pinhole.so (found earlier in the search order)");
  EXPECT_TRUE(r.refused().empty());
}

TEST(PluginRegistry, SearchOrderIsExplicitThenEnvironmentThenExecutableThenPrefix) {
  ::setenv("AVM_PLUGIN_PATH", (kDir + "/shadow:" + kDir + "/good").c_str(), 1);
  DiscoveryOptions o;
  o.plugin_dirs = {kDir + "/stripped", kDir + "/good"};
  o.probe_in_child = false;
  const PluginRegistry r = PluginRegistry::discover(o);
  ::unsetenv("AVM_PLUGIN_PATH");
  std::vector<std::string> origins;
  for (const auto& d : r.search_dirs()) origins.push_back(d.origin);
  // good/ reached again through AVM_PLUGIN_PATH is scanned once.
  EXPECT_THAT(origins, ElementsAre("--plugin-dir", "--plugin-dir", "AVM_PLUGIN_PATH", "executable",
                                   "install prefix"));
  EXPECT_EQ(r.search_dirs()[2].path, kDir + "/shadow");
  EXPECT_EQ(r.search_dirs()[3].path, executable_plugin_dir());
  EXPECT_EQ(r.search_dirs()[4].path, install_prefix_plugin_dir());
  EXPECT_NE(r.find(AVM_FAMILY_CAMERA_MODEL, "test_stripped"), nullptr);
  ASSERT_EQ(r.shadowed().size(), 1u);
  EXPECT_EQ(r.shadowed()[0].path, kDir + "/shadow/libtest_shadow_pinhole.so");
}

TEST(PluginRegistry, MissingDirectoryIsListedNotFatal) {
  const PluginRegistry r = PluginRegistry::discover(only({"/nonexistent/avm"}));
  ASSERT_EQ(r.search_dirs().size(), 1u);
  EXPECT_FALSE(r.search_dirs()[0].exists);
  EXPECT_TRUE(r.plugins().empty());
}

TEST(PluginRegistry, CreateReportsEveryBadParameterAtOnce) {
  const PluginRegistry r = PluginRegistry::discover(only({kDir + "/good"}, false));
  sdk::ParamSet params;
  params.set("fx", sdk::ParamValue::String("abc"));
  params.set("width", sdk::ParamValue::Int(0));
  params.set("fz", sdk::ParamValue::Double(1.0));
  try {
    r.create(AVM_FAMILY_CAMERA_MODEL, "test_pinhole", params);
    FAIL() << "expected an error";
  } catch (const sdk::Error& e) {
    EXPECT_EQ(e.status(), AVM_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(std::string(e.what()),
              "camera_model 'test_pinhole' (" + kDir +
                  "/good/libtest_pinhole.so): parameter 'fx': expected double in [1, 100000] "
                  "[px], got string \"abc\"; parameter 'width': expected integer in [1, 16384] "
                  "[px], got 0; parameter 'fz': unknown (known: fx, fy, cx, cy, width, height)");
  }
}

TEST(PluginRegistry, CreateNamesAnUnknownPluginAndTheAvailableOnes) {
  const PluginRegistry r = PluginRegistry::discover(only({kDir + "/good"}, false));
  try {
    r.create(AVM_FAMILY_CAMERA_MODEL, "fisheye", {});
    FAIL() << "expected an error";
  } catch (const sdk::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "no camera_model plugin named 'fisheye' (available: test_pinhole, "
              "test_shifted_camera)");
  }
}

TEST(PluginRegistry, CreateReportsAThrowingConstructor) {
  const PluginRegistry r = PluginRegistry::discover(only({kDir + "/broken"}, false));
  try {
    r.create(AVM_FAMILY_CAMERA_MODEL, "throwing_camera", {});
    FAIL() << "expected an error";
  } catch (const sdk::Error& e) {
    EXPECT_EQ(e.status(), AVM_ERROR_EXCEPTION);
    EXPECT_EQ(std::string(e.what()),
              "camera_model 'throwing_camera' (" + kDir +
                  "/broken/libtest_throwing_ctor.so): exception inside the plugin during create: "
                  "constructor refuses: no calibration for this camera");
  }
}

TEST(PluginRegistry, InstancesOutliveTheRegistryAndWork) {
  auto r =
      std::make_unique<PluginRegistry>(PluginRegistry::discover(only({kDir + "/stripped"}, false)));
  PluginInstance camera = r->create(AVM_FAMILY_CAMERA_MODEL, "test_stripped",
                                    sdk::ParamSet().set("fx", sdk::ParamValue::Int(500)));
  r.reset();
  const auto model = camera.client<sdk::CameraModel, avm_camera_model_table>();
  sdk::Vec2 uv{};
  ASSERT_TRUE(model.project({1.0, 0.0, 2.0}, &uv));
  EXPECT_DOUBLE_EQ(uv[0], 500.0 * 0.5 + 319.5);
  EXPECT_DOUBLE_EQ(uv[1], 239.5);
  EXPECT_FALSE(model.project({0.0, 0.0, -1.0}, &uv));
}

}  // namespace
}  // namespace avm::plugin
