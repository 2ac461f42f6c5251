// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/config.h"

#include <gtest/gtest.h>

namespace avm::config {
namespace {

TEST(Config, DefaultClassesAreDesignSection5) {
  const std::vector<SemanticClass> c = default_classes();
  ASSERT_EQ(c.size(), 6u);
  const char* names[] = {"background",     "lane_line", "parking_slot_line",
                         "zebra_crossing", "arrow",     "other_paint"};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(c[i].id, i);
    EXPECT_EQ(c[i].name, names[i]);
  }
  EXPECT_EQ(c[0].spq_weight, 0.0);  // the floor carries no loop evidence
}

TEST(Config, EqualityComparesContentNotLocations) {
  Config a;
  Config b;
  b.frontend.matcher.location.line = 12;
  EXPECT_TRUE(a == b);
  b.frontend.matcher.params.set("max_iter", sdk::ParamValue::Int(3));
  EXPECT_FALSE(a == b);
  Config c;
  c.output.dds.domain_id = 1;
  EXPECT_FALSE(a == c);
  Config d;
  d.classes[2].spq_weight = 0.5;
  EXPECT_FALSE(a == d);
  Config e;
  e.rig.overrides.push_back(Override{"bev.width_px", DocNode::Scalar("10", false, {}), {}});
  EXPECT_FALSE(a == e);
}

TEST(Config, NamesModes) {
  EXPECT_STREQ(run_mode_name(RunMode::kRealtime), "realtime");
  EXPECT_STREQ(pose_graph_mode_name(PoseGraphMode::kSe2), "se2");
  EXPECT_FALSE(PluginSlot{}.enabled());
}

}  // namespace
}  // namespace avm::config
