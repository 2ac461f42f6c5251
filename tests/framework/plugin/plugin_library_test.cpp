// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/plugin/plugin_library.h"

#include <gtest/gtest.h>

#include <string>
#include <variant>

namespace avm::plugin {
namespace {

const std::string kDir = AVM_TEST_PLUGIN_DIR;

// The refusal reason for a library, or "" when it loads.
std::string reason(const std::string& relative) {
  auto loaded = load_plugin_library(kDir + "/" + relative);
  if (auto* r = std::get_if<std::string>(&loaded)) return *r;
  return "";
}

TEST(PluginLibrary, LoadsAGoodPluginAndCopiesItsDescriptor) {
  auto loaded = load_plugin_library(kDir + "/good/libtest_pinhole.so");
  ASSERT_TRUE(std::holds_alternative<PluginLibrary>(loaded)) << std::get<std::string>(loaded);
  const PluginInfo& info = std::get<PluginLibrary>(loaded).info();
  EXPECT_EQ(info.family, AVM_FAMILY_CAMERA_MODEL);
  EXPECT_EQ(info.name, "test_pinhole");
  EXPECT_EQ(info.version, "1.0.0");
  EXPECT_EQ(info.api_minor, static_cast<uint32_t>(AVM_ABI_MINOR));
  ASSERT_EQ(info.params.size(), 6u);
  EXPECT_EQ(info.params[0].name, "fx");
  EXPECT_EQ(info.params[0].expectation(), "double in [1, 100000] [px]");
  EXPECT_NE(info.build_fingerprint.find("compiler=gcc"), std::string::npos);
  EXPECT_NE(info.build_fingerprint.find("sdk=0.1.0 (git "), std::string::npos);
}

TEST(PluginLibrary, RefusesATextFile) {
  EXPECT_EQ(reason("broken/libtext_file.so"),
            "not a shared object for this machine (not an ELF file)");
}

TEST(PluginLibrary, RefusesAnotherAbiMajor) {
  EXPECT_EQ(reason("broken/libtest_broken_abi2_only.so"),
            "built for plugin ABI 2; this host speaks 0");
}

TEST(PluginLibrary, RefusesATableSmallerThanItsMinorRequires) {
  const size_t have = offsetof(avm_camera_model_table, unproject);
  EXPECT_EQ(reason("broken/libtest_broken_small_table.so"),
            "camera_model table: struct size " + std::to_string(have) + " < " +
                std::to_string(sizeof(avm_camera_model_table)) + " required by API 0.1");
}

TEST(PluginLibrary, AcceptsALargerTableOfANewerMinor) {
  auto loaded = load_plugin_library(kDir + "/newer_minor/libtest_newer_minor.so");
  ASSERT_TRUE(std::holds_alternative<PluginLibrary>(loaded)) << std::get<std::string>(loaded);
  EXPECT_EQ(std::get<PluginLibrary>(loaded).info().api_minor, static_cast<uint32_t>(AVM_ABI_MINOR + 1));
}

TEST(PluginLibrary, RefusesAnUnknownFamily) {
  EXPECT_EQ(reason("broken/libtest_broken_unknown_family.so"),
            "unknown plugin family 42 (this host knows camera_model, stitcher, flare_remover, "
            "segmenter, fusion_mode, matcher, loop_detector, source)");
}

TEST(PluginLibrary, RefusesALibraryWithoutTheQuerySymbol) {
  EXPECT_EQ(reason("broken/libtest_broken_missing_query.so"),
            "no avm_plugin_query_v0 symbol (not an avm-slam plugin, or built without "
            "AVM_REGISTER_PLUGIN)");
}

TEST(PluginLibrary, RefusesAnUnresolvedSymbolNamingIt) {
  EXPECT_EQ(reason("broken/libtest_broken_unresolved.so"),
            "unresolved symbol avm_test_symbol_nobody_defines");
}

TEST(PluginLibrary, LoadsAStrippedPlugin) { EXPECT_EQ(reason("stripped/libtest_stripped.so"), ""); }

TEST(PluginLibrary, RequiredTableSizeCoversEveryFamily) {
  for (int f = AVM_FAMILY_CAMERA_MODEL; f <= AVM_FAMILY_SOURCE; ++f) {
    EXPECT_GT(required_table_size(static_cast<avm_family>(f), 1), sizeof(avm_table_common)) << f;
  }
  EXPECT_EQ(required_table_size(static_cast<avm_family>(99), 1), 0u);
}

}  // namespace
}  // namespace avm::plugin
