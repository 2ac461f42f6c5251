// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/registry_plugin_schemas.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fake_plugin_schemas.h"
#include "framework/config/config_loader.h"

namespace avm::config {
namespace {

using ::testing::ElementsAre;

plugin::PluginRegistry good_plugins() {
  plugin::DiscoveryOptions o;
  o.plugin_dirs = {std::string(AVM_TEST_PLUGIN_DIR) + "/good"};
  o.use_environment = false;
  o.use_executable_dir = false;
  o.use_install_prefix = false;
  return plugin::PluginRegistry::discover(o);
}

TEST(RegistryPluginSchemas, ServesTheDiscoveredDeclarations) {
  const plugin::PluginRegistry registry = good_plugins();
  const RegistryPluginSchemas schemas(registry);
  EXPECT_THAT(schemas.names(AVM_FAMILY_CAMERA_MODEL),
              ElementsAre("test_pinhole", "test_shifted_camera"));
  EXPECT_THAT(schemas.names(AVM_FAMILY_SEGMENTER), ElementsAre("test_threshold_segmenter"));
  EXPECT_TRUE(schemas.names(AVM_FAMILY_MATCHER).empty());
  const auto* specs = schemas.find(AVM_FAMILY_CAMERA_MODEL, "test_pinhole");
  ASSERT_NE(specs, nullptr);
  EXPECT_EQ(specs->front().name, "fx");
  EXPECT_EQ(schemas.find(AVM_FAMILY_SEGMENTER, "test_pinhole"), nullptr);
}

TEST(RegistryPluginSchemas, ConfigIsCheckedAgainstRealPlugins) {
  const plugin::PluginRegistry registry = good_plugins();
  const RegistryPluginSchemas schemas(registry);
  const auto problems = testing::problems_of([&] {
    load_config_text(
        "config_version: 1\nfrontend:\n  segmenter:\n    plugin: test_threshold_segmenter\n"
        "    params: {threshold: 300}\n  matcher: {plugin: icp}\n",
        "x.yaml", {}, &schemas);
  });
  EXPECT_THAT(problems,
              ElementsAre("x.yaml:5:25: frontend.segmenter.params.threshold: expected integer in "
                          "[0, 255], got 300",
                          "x.yaml:6:21: frontend.matcher.plugin: unknown matcher plugin \"icp\"; "
                          "available: none"));
  const LoadedConfig ok = load_config_text(
      "config_version: 1\nfrontend: {segmenter: {plugin: test_threshold_segmenter}}\n", "x.yaml",
      {}, &schemas);
  EXPECT_EQ(ok.config.frontend.segmenter.params.size(), 2u);
}

}  // namespace
}  // namespace avm::config
