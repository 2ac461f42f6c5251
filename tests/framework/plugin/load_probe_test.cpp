// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/plugin/load_probe.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/support/sanitizers.h"

namespace avm::plugin {
namespace {

const std::string kDir = AVM_TEST_PLUGIN_DIR;

TEST(LoadProbe, ReportsASegfaultInAStaticInitializer) {
  AVM_SKIP_UNDER_ASAN("it handles the SIGSEGV itself");
  const ProbeResult r = probe_library_in_child(kDir + "/crashing/libtest_static_segfault.so", {});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason, "crashed during load (SIGSEGV)");
}

TEST(LoadProbe, ReportsAThrowingStaticInitializer) {
  AVM_SKIP_UNDER_ASAN("the exception cannot unwind through its dlopen interceptor");
  const ProbeResult r = probe_library_in_child(kDir + "/crashing/libtest_static_throw.so", {});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason,
            "exception thrown during load (a static initializer?): static initializer throws");
}

TEST(LoadProbe, PassesOnTheLoadersRefusal) {
  const ProbeResult r = probe_library_in_child(kDir + "/broken/libtest_broken_abi2_only.so", {});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason, "built for plugin ABI 2; this host speaks 0");
}

TEST(LoadProbe, AcceptsAGoodPlugin) {
  ProbeOptions options;
  options.create_with_defaults = true;
  const ProbeResult r = probe_library_in_child(kDir + "/good/libtest_pinhole.so", options);
  EXPECT_TRUE(r.ok) << r.reason;
}

TEST(LoadProbe, CreateWithDefaultsReportsAThrowingConstructor) {
  ProbeOptions options;
  options.create_with_defaults = true;
  const ProbeResult r = probe_library_in_child(kDir + "/broken/libtest_throwing_ctor.so", options);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason,
            "exception inside the plugin during create: constructor refuses: no calibration for "
            "this camera");
}

}  // namespace
}  // namespace avm::plugin
