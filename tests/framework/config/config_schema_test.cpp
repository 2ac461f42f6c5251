// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/config_schema.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "framework/config/document.h"
#include "framework/config/source_file.h"

namespace avm::config {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ConfigSchema, DocsNameEveryKey) {
  const std::string docs = read(std::string(AVM_SOURCE_DIR) + "/docs/configuration.md");
  ASSERT_FALSE(docs.empty());
  for (const auto& path : schema_key_paths(config_schema())) {
    EXPECT_THAT(docs, ::testing::HasSubstr("`" + path + "`")) << "undocumented key " << path;
  }
}

// configs/default.yaml states every kernel key (with its comment), so it doubles as reference.
TEST(ConfigSchema, DefaultFileStatesEveryKey) {
  const DocNode root = parse_document(read_source_file(kBuiltinDefaultConfig), "default");
  for (const auto& path : schema_key_paths(config_schema())) {
    const DocNode* node = &root;
    std::string rest = path;
    while (node != nullptr && !rest.empty()) {
      const size_t dot = rest.find('.');
      std::string key = rest.substr(0, dot);
      rest = dot == std::string::npos ? "" : rest.substr(dot + 1);
      if (key.size() > 2 && key.compare(key.size() - 2, 2, "[]") == 0) {
        key.resize(key.size() - 2);
        node = node->find(key);
        node = node != nullptr && !node->items.empty() ? &node->items[0] : nullptr;
      } else {
        node = node->find(key);
      }
    }
    EXPECT_NE(node, nullptr) << "configs/default.yaml lacks " << path;
  }
}

TEST(ConfigSchema, SlotsAreTypedByTheirFamily) {
  const Field& root = config_schema();
  EXPECT_EQ(root.child("source")->child("plugin")->family, AVM_FAMILY_SOURCE);
  EXPECT_EQ(root.child("fusion")->child("plugin")->family, AVM_FAMILY_FUSION_MODE);
  const Field* fe = root.child("frontend");
  EXPECT_EQ(fe->child("stitcher")->child("plugin")->family, AVM_FAMILY_STITCHER);
  EXPECT_EQ(fe->child("flare_remover")->child("plugin")->family, AVM_FAMILY_FLARE_REMOVER);
  EXPECT_EQ(fe->child("segmenter")->child("plugin")->family, AVM_FAMILY_SEGMENTER);
  EXPECT_EQ(fe->child("matcher")->child("plugin")->family, AVM_FAMILY_MATCHER);
  EXPECT_EQ(root.child("backend")->child("loop_detector")->child("plugin")->family,
            AVM_FAMILY_LOOP_DETECTOR);
  EXPECT_EQ(root.child("config_version")->presence, Presence::kRequired);
  EXPECT_EQ(root.child("output")->child("run_dir")->path_base, PathBase::kWorkingDirectory);
}

}  // namespace
}  // namespace avm::config
