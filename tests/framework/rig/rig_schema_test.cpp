// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/rig/rig_schema.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace avm::rig {
namespace {

TEST(RigSchema, DocsNameEveryKey) {
  std::ifstream in(std::string(AVM_SOURCE_DIR) + "/docs/rig.md");
  std::ostringstream docs;
  docs << in.rdbuf();
  ASSERT_FALSE(docs.str().empty());
  for (const auto& path : config::schema_key_paths(rig_schema())) {
    EXPECT_THAT(docs.str(), ::testing::HasSubstr("`" + path + "`")) << "undocumented key " << path;
  }
}

TEST(RigSchema, CamerasNeedAModelAndAPose) {
  const config::Field* cameras = rig_schema().child("cameras");
  ASSERT_NE(cameras, nullptr);
  EXPECT_EQ(cameras->kind, config::FieldKind::kRecords);
  EXPECT_EQ(cameras->min_items, 1u);
  EXPECT_EQ(cameras->child("model")->family, AVM_FAMILY_CAMERA_MODEL);
  EXPECT_FALSE(cameras->child("model")->plugin_optional);
  EXPECT_EQ(cameras->child("T_base_cam")->presence, config::Presence::kRequired);
  EXPECT_EQ(rig_schema().child("wheels")->presence, config::Presence::kOptional);
  EXPECT_EQ(rig_schema().child("imu")->presence, config::Presence::kOptional);
}

}  // namespace
}  // namespace avm::rig
