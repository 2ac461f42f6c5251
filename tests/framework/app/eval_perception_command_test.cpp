// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// `avm-slam eval-perception` end to end with test_sensor_source (BEV and truth images) and the
// test threshold segmenter: the tables, the JSON, and the errors a user meets first.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "command_runner.h"

namespace avm::testing {
namespace {

using ::testing::HasSubstr;

const std::string kConfig = std::string(AVM_TEST_DATA_DIR) + "/config/simulate_small.yaml";
const std::string kPlugins = " --plugin-dir " + std::string(AVM_TEST_PLUGIN_DIR) + "/runtime" +
                             " --plugin-dir " + std::string(AVM_TEST_PLUGIN_DIR) + "/good" +
                             " --plugin-dir " + std::string(AVM_PLUGIN_OUTPUT_DIR);

TEST(EvalPerceptionCommand, ScoresTheSegmenterOnFlaredAndFlareFreeFrames) {
  const std::string json = ::testing::TempDir() + "eval_perception.json";
  const CommandResult r =
      run_avm_slam("eval-perception --config " + kConfig + kPlugins +
                   " --set frontend.segmenter.plugin=test_threshold_segmenter --every 2"
                   " --flare-heavy 0.5 --json " +
                   json);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 1 s at 10 Hz: 11 BEV frames, every 2nd scored (6), the top half by flare coverage (3).
  EXPECT_THAT(r.out, HasSubstr("11 BEV frames read, 6 scored, 3 flare-heavy"));
  EXPECT_THAT(r.out, HasSubstr("segmentation IoU, flare-heavy frames:"));
  EXPECT_THAT(r.out, HasSubstr("flare_free"));
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j["sampled_frames"], 6);
  EXPECT_TRUE(j["flare_heavy"].contains("flared"));
  EXPECT_FALSE(j["flare_heavy"].contains("flare_removed"));  // no flare remover configured
  EXPECT_TRUE(j["gap_closed"].is_null());
}

TEST(EvalPerceptionCommand, SaysWhatIsMissing) {
  CommandResult r = run_avm_slam("eval-perception --config " + kConfig + kPlugins);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("frontend.segmenter.plugin is empty"));
  r = run_avm_slam("eval-perception --config " + kConfig + kPlugins +
                   " --set frontend.segmenter.plugin=test_threshold_segmenter"
                   " --set source.params.truth_images=false");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("must stream bev and truth_images"));
}

}  // namespace
}  // namespace avm::testing
