// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "command_runner.h"
#include "tests/support/sanitizers.h"

namespace avm::testing {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
const std::string kDir = AVM_TEST_PLUGIN_DIR;

TEST(PluginsCommand, ListsGoodPluginsAndEveryRefusalWithTheHostAlive) {
  AVM_SKIP_UNDER_ASAN("it intercepts dlopen and SIGSEGV");
  const CommandResult r = run_avm_slam("plugins --plugin-dir " + kDir + "/broken --plugin-dir " +
                                       kDir + "/crashing --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto listing = nlohmann::json::parse(r.out);
  std::vector<std::string> names;
  for (const auto& p : listing["plugins"]) names.push_back(p["name"]);
  EXPECT_THAT(names, ::testing::IsSupersetOf({"dup_camera", "survivor_camera", "throwing_camera"}));
  std::vector<std::string> reasons;
  for (const auto& x : listing["refused"]) reasons.push_back(x["reason"]);
  EXPECT_THAT(reasons,
              ::testing::IsSupersetOf({"crashed during load (SIGSEGV)",
                                       "built for plugin ABI 2; this host speaks 0",
                                       "unresolved symbol avm_test_symbol_nobody_defines"}));
  EXPECT_EQ(listing["shadowed"].size(), 1u);  // crashing/'s survivor_camera
}

TEST(PluginsCommand, TextListingShowsRefusedAndShadowedSections) {
  const CommandResult r =
      run_avm_slam("plugins --plugin-dir " + kDir + "/good --plugin-dir " + kDir + "/shadow");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, ContainsRegex("camera_model +test_pinhole"));  // columns fit the names
  EXPECT_THAT(r.out, HasSubstr("Shadowed (1):\n  " + kDir +
                               "/shadow/libtest_shadow_pinhole.so: camera_model plugin "
                               "'test_pinhole' is shadowed by " +
                               kDir + "/good/libtest_pinhole.so"));
}

TEST(PluginsCommand, DescribeShowsTheParameterSchema) {
  const CommandResult r =
      run_avm_slam("plugins --plugin-dir " + kDir + "/good --describe test_threshold_segmenter");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("test_threshold_segmenter (segmenter) 1.0.0"));
  EXPECT_THAT(r.out, HasSubstr("    threshold: integer in [0, 255], default 128\n"
                               "        gray level above which a pixel is paint\n"));
}

TEST(PluginsCommand, DescribeOfAnUnknownNameIsAUsageError) {
  const CommandResult r = run_avm_slam("plugins --plugin-dir " + kDir + "/good --describe nope");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("avm-slam plugins: no plugin named 'nope' (discovered: "));
}

TEST(PluginsCommand, CheckCreatesEachPluginWithDefaults) {
  const CommandResult r = run_avm_slam("plugins --plugin-dir " + kDir + "/broken --check --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto listing = nlohmann::json::parse(r.out);
  bool found = false;
  for (const auto& x : listing["refused"]) {
    if (x["library"] == kDir + "/broken/libtest_throwing_ctor.so") {
      found = true;
      EXPECT_EQ(x["reason"],
                "exception inside the plugin during create: constructor refuses: no "
                "calibration for this camera");
    }
  }
  EXPECT_TRUE(found) << r.out;
}

TEST(PluginsCommand, BuildTreeBinaryFindsBuildTreePluginsWithoutInstalling) {
  const CommandResult r = run_avm_slam("plugins --json", "env -u AVM_PLUGIN_PATH");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto listing = nlohmann::json::parse(r.out);
  ASSERT_FALSE(listing["search_path"].empty());
  bool found_executable_dir = false;
  for (const auto& d : listing["search_path"]) {
    if (d["origin"] == "executable") {
      found_executable_dir = true;
      EXPECT_EQ(d["path"], std::string(AVM_PLUGIN_OUTPUT_DIR));
      EXPECT_TRUE(d["exists"].get<bool>());
    }
  }
  EXPECT_TRUE(found_executable_dir);
  ASSERT_FALSE(listing["plugins"].empty()) << "no in-tree plugin found beside the executable";
  for (const auto& p : listing["plugins"]) {
    EXPECT_THAT(p["library"].get<std::string>(), ::testing::StartsWith(AVM_PLUGIN_OUTPUT_DIR));
  }
}

}  // namespace
}  // namespace avm::testing
