// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `ordinary` and `spq` libraries as the kernel uses them (plugins/loops/core/
// loop_detector_plugin.h): created through the build tree's registry, handed an `icp_line`
// instance, called through their C tables (sdk::LoopDetector and the raw table): parameters,
// errors at the boundary, the capacity protocol, and the loader's refusal of loop-detector
// tables of the replaced 0.4 layout.
#include "plugins/loops/core/loop_detector_plugin.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <variant>
#include <vector>

#include "framework/plugin/plugin_library.h"
#include "tests/plugins/loops/core/loop_matcher.h"
#include "tests/plugins/loops/core/loop_scene.h"

namespace avm::loops {
namespace {

using matchers::to_avm_pose;
using sdk::ParamSet;
using sdk::ParamValue;
using testing::view;

plugin::PluginInstance create(const std::string& name, const ParamSet& params = {}) {
  plugin::InstanceOptions o;
  o.instance_name = "backend.loop_detector";
  return avm::testing::build_tree_registry().create(AVM_FAMILY_LOOP_DETECTOR, name, params, o);
}

std::string create_error(const std::string& name, const ParamSet& params) {
  try {
    create(name, params);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> param_names(const std::string& name) {
  const plugin::PluginLibrary* library =
      avm::testing::build_tree_registry().find(AVM_FAMILY_LOOP_DETECTOR, name);
  EXPECT_NE(library, nullptr) << name;
  std::vector<std::string> names;
  if (library != nullptr) {
    for (const auto& spec : library->info().params) {
      names.push_back(spec.name);
    }
  }
  return names;
}

TEST(LoopDetectorPlugin, BothPluginsDeclareTheirParameters) {
  const std::vector<std::string> common{"search_radius_m",
                                        "exclude_recent_submaps",
                                        "max_candidates",
                                        "search_window_m",
                                        "search_window_deg",
                                        "coarse_resolution_m",
                                        "coarse_sigma_m",
                                        "min_coarse_score",
                                        "max_ambiguity",
                                        "ambiguity_radius_m",
                                        "min_score",
                                        "min_overlap_points",
                                        "consistency_check",
                                        "consistency_translation_m",
                                        "consistency_rotation_deg",
                                        "consistency_max_keyframe_gap"};
  EXPECT_EQ(param_names("ordinary"), common);
  std::vector<std::string> spq = common;
  spq.insert(spq.end(), {"class_weights", "min_class_points", "min_prescore"});
  EXPECT_EQ(param_names("spq"), spq);
  // The declared defaults are LoopOptions' (the SPQ weights as rows of (class, weight)).
  const plugin::PluginLibrary* library =
      avm::testing::build_tree_registry().find(AVM_FAMILY_LOOP_DETECTOR, "spq");
  ASSERT_NE(library, nullptr);
  for (const auto& spec : library->info().params) {
    if (spec.name == "class_weights") {
      EXPECT_EQ(spec.default_value.as_array(),
                (std::vector<double>{1, 0.1, 2, 0.1, 3, 1.0, 4, 1.0, 5, 0.5}));
    }
    if (spec.name == "search_window_deg") {
      EXPECT_NEAR(spec.default_value.as_double(), 15.0, 1e-12);
    }
  }
}

TEST(LoopDetectorPlugin, BadParametersAreRefusedNamingThem) {
  EXPECT_NE(create_error("ordinary", ParamSet().set("search_radius_m", ParamValue::Double(-1.0)))
                .find("parameter 'search_radius_m'"),
            std::string::npos);
  EXPECT_NE(create_error("ordinary", ParamSet().set("min_prescore", ParamValue::Double(1.0)))
                .find("parameter 'min_prescore': unknown"),
            std::string::npos);
  EXPECT_NE(create_error("spq",
                         ParamSet().set("class_weights", ParamValue::Array({3, 1.0, 3, 2.0}, 2, 2)))
                .find("parameter 'class_weights': row 1: class 3 given twice"),
            std::string::npos);
  EXPECT_NE(create_error("spq", ParamSet().set("min_prescore", ParamValue::Double(5.0)))
                .find("parameter 'class_weights': the weights sum to 2.7 < min_prescore 5"),
            std::string::npos);
  EXPECT_NE(create_error("spq", ParamSet()
                                    .set("search_window_m", ParamValue::Double(50.0))
                                    .set("coarse_resolution_m", ParamValue::Double(0.02)))
                .find("parameter 'search_window_m': expected at most 1000 cells"),
            std::string::npos);
}

// The spq plugin's raw table: every entry before set_matcher, a null matcher, a matcher of API
// minor 3, a second set_matcher.
TEST(LoopDetectorPlugin, SetMatcherComesFirstAndOnce) {
  const plugin::PluginInstance detector = create("spq");
  const auto* table = detector.table<avm_loop_detector_table>();
  ASSERT_EQ(table->api_minor, 5u);
  const std::vector<avm_point> points =
      testing::keyframe_points(testing::distinctive_aisle(), {-1.0, 0.3, 0.05}, 8);
  const avm_point_cloud_view cloud = view(points);
  const avm_pose identity = to_avm_pose({}, 0.0);
  avm_error error{};
  avm_loop_candidate out[4];
  size_t count = 0;
  EXPECT_EQ(table->detect(detector.handle(), 1, &cloud, &identity, out, 4, &count, &error),
            AVM_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(error.message).find("loop detector 'spq': detect before set_matcher"),
            std::string::npos)
      << error.message;
  EXPECT_EQ(table->add_submap(detector.handle(), 1, &cloud, &identity, &error),
            AVM_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(table->update_poses(detector.handle(), nullptr, nullptr, 0, &error),
            AVM_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(table->set_matcher(detector.handle(), nullptr, nullptr, &error),
            AVM_ERROR_INVALID_ARGUMENT);
  EXPECT_STREQ(error.message, "set_matcher: null matcher table or instance");

  const plugin::PluginInstance matcher = testing::icp_line_instance();
  avm_matcher_table old = *matcher.table<avm_matcher_table>();
  old.api_minor = 3;
  EXPECT_EQ(table->set_matcher(detector.handle(), &old, matcher.handle(), &error),
            AVM_ERROR_INVALID_ARGUMENT);
  EXPECT_STREQ(error.message,
               "set_matcher: the matcher implements API minor 3 < 4 (no set_target / "
               "match_target)");
  auto client = detector.client<sdk::LoopDetector, avm_loop_detector_table>();
  client.set_matcher(matcher.table<avm_matcher_table>(), matcher.handle());
  try {
    client.set_matcher(matcher.table<avm_matcher_table>(), matcher.handle());
    ADD_FAILURE() << "a second set_matcher was accepted";
  } catch (const sdk::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "set_matcher: loop detector 'spq': set_matcher called twice (the matcher is handed "
              "over once)");
  }
  try {
    client.update_poses({1, 2}, {identity});
    ADD_FAILURE() << "mismatched update_poses was accepted";
  } catch (const sdk::Error& e) {
    EXPECT_EQ(std::string(e.what()), "update_poses: 2 ids but 1 poses");
  }
}

// Three copies of a distinctive submap around the keyframe (+ exclude_recent_submaps far ones):
// detect with capacity 0 fails with AVM_ERROR_CAPACITY and the count; the retry returns the
// same three accepted rows (had it detected again, they would read "already accepted"),
// byte-identical to a second instance given room at once; a later call detects anew.
TEST(LoopDetectorPlugin, CapacityProtocolReturnsTheKeptResultOnTheRetry) {
  const plugin::PluginInstance matcher_a = testing::icp_line_instance();
  const plugin::PluginInstance matcher_b = testing::icp_line_instance();
  const plugin::PluginInstance a = create("spq");
  const plugin::PluginInstance b = create("spq");
  const auto scene = testing::distinctive_aisle();
  const auto submap = testing::submap_along(scene, {-6.0, 0.0, 0.0}, 1);
  for (const auto* pair : {&a, &b}) {
    auto client = pair->client<sdk::LoopDetector, avm_loop_detector_table>();
    const plugin::PluginInstance& m = pair == &a ? matcher_a : matcher_b;
    client.set_matcher(m.table<avm_matcher_table>(), m.handle());
    for (int64_t id = 1; id <= 3 + LoopOptions{}.exclude_recent_submaps; ++id) {
      const Pose2 T = id <= 3 ? Pose2{-6.0, -0.05 * static_cast<double>(id - 1), 0.0}
                              : Pose2{1000.0 * static_cast<double>(id), 0.0, 0.0};
      client.add_submap(id, view(submap.points), to_avm_pose(T, 0.0));
    }
  }
  const Pose2 T_world_kf{-1.0, 0.3, 0.05};
  const auto keyframe = testing::keyframe_points(scene, T_world_kf, 8);
  const avm_point_cloud_view cloud = view(keyframe);
  const avm_pose estimate =
      to_avm_pose({T_world_kf.x + 2.43, T_world_kf.y + 1.76, T_world_kf.yaw + 4.0 * kDegree}, 0.0);
  const auto* table = a.table<avm_loop_detector_table>();
  size_t count = 0;
  avm_error error{};
  EXPECT_EQ(table->detect(a.handle(), 40, &cloud, &estimate, nullptr, 0, &count, &error),
            AVM_ERROR_CAPACITY);
  EXPECT_EQ(count, 3u);
  EXPECT_STREQ(error.message, "3 loop candidates, capacity 0");
  std::vector<avm_loop_candidate> rows(count);
  ASSERT_EQ(
      table->detect(a.handle(), 40, &cloud, &estimate, rows.data(), rows.size(), &count, &error),
      AVM_OK)
      << error.message;
  ASSERT_EQ(count, 3u);
  for (const avm_loop_candidate& row : rows) {
    EXPECT_EQ(row.accepted, 1) << row.reason;
  }
  auto client_b = b.client<sdk::LoopDetector, avm_loop_detector_table>();
  const std::vector<avm_loop_candidate> direct = client_b.detect(40, cloud, estimate);
  ASSERT_EQ(direct.size(), 3u);
  static_assert(sizeof(avm_loop_candidate) == 504, "abi.h: avm_loop_candidate is padding-free");
  // Byte-identical rows are the point (the struct has no padding).
  // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
  EXPECT_EQ(std::memcmp(direct.data(), rows.data(), 3 * sizeof(avm_loop_candidate)), 0);

  auto client_a = a.client<sdk::LoopDetector, avm_loop_detector_table>();
  const std::vector<avm_loop_candidate> later = client_a.detect(40, cloud, estimate);
  ASSERT_EQ(later.size(), 3u);
  for (const avm_loop_candidate& row : later) {
    EXPECT_STREQ(row.reason, "rejected: already accepted");
  }
}

TEST(LoopDetectorPlugin, LoaderRefusesTheReplacedLayoutAndAShortTable) {
  const auto reason = [](const std::string& file) -> std::string {
    auto loaded = plugin::load_plugin_library(std::string(AVM_LOOP_LAYOUT_DIR) + "/" + file);
    if (auto* r = std::get_if<std::string>(&loaded)) {
      return *r;
    }
    return "";
  };
  EXPECT_EQ(reason("libtest_loop_minor4_layout.so"),
            "loop_detector table: API 0.4 has the provisional loop-detector layout that API 0.5 "
            "replaced; rebuild the plugin against SDK ABI 0.5 or newer");
  EXPECT_EQ(reason("libtest_loop_short_table.so"),
            "loop_detector table: struct size " +
                std::to_string(offsetof(avm_loop_detector_table, detect)) + " < " +
                std::to_string(sizeof(avm_loop_detector_table)) + " required by API 0.5");
  EXPECT_EQ(plugin::required_table_size(AVM_FAMILY_LOOP_DETECTOR, 5),
            sizeof(avm_loop_detector_table));
}

}  // namespace
}  // namespace avm::loops
