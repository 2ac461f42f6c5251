// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/data_clock.h"

#include <gtest/gtest.h>

#include "framework/plugin/instance_host.h"

namespace avm::runtime {
namespace {

TEST(DataClock, ReadsZeroUntilSetThenTheLatestStamp) {
  DataClock clock;
  const auto now = clock.function();
  EXPECT_EQ(now(), 0);
  clock.set_now_ns(1'500'000'000);
  EXPECT_EQ(clock.now_ns(), 1'500'000'000);
  EXPECT_EQ(now(), 1'500'000'000) << "the function reads the clock, not a copy";
}

TEST(DataClock, IsWhatAPluginSeesThroughHostServices) {
  DataClock clock;
  const plugin::InstanceHost host(nullptr, "test", clock.function(), {"test"});
  const avm_host_services* services = host.services();
  clock.set_now_ns(7'000'000'001);
  EXPECT_EQ(services->now_ns(services->context), 7'000'000'001);
}

}  // namespace
}  // namespace avm::runtime
