// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `icp_point` and `icp_line` libraries as the kernel uses them: created through the build
// tree's registry, called through their C tables (sdk::Matcher). Checks the ABI result (pose,
// covariance layout, the planar block), match() = set_target + match_target, parameter
// validation and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"
#include "framework/plugin/plugin_registry.h"
#include "plugins/matchers/core/planar_pose.h"
#include "tests/plugins/matchers/core/semantic_scene.h"
#include "tests/support/build_tree_registry.h"

namespace avm::matchers {
namespace {

using sdk::ParamSet;
using sdk::ParamValue;

plugin::PluginInstance create(const std::string& name, const ParamSet& params = {}) {
  plugin::InstanceOptions o;
  o.instance_name = "frontend.matcher";
  return avm::testing::build_tree_registry().create(AVM_FAMILY_MATCHER, name, params, o);
}

std::string create_error(const std::string& name, const ParamSet& params) {
  try {
    create(name, params);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

avm_point_cloud_view view(const std::vector<avm_point>& points, int64_t stamp_ns = 0) {
  return {stamp_ns, points.data(), points.size()};
}

class IcpMatcherPluginTest : public ::testing::TestWithParam<std::string> {};

TEST_P(IcpMatcherPluginTest, RegistersThroughTheAbi) {
  const plugin::PluginInstance instance = create(GetParam());
  const auto matcher = instance.client<sdk::Matcher, avm_matcher_table>();
  const auto scene = testing::garage_scene();
  const std::vector<avm_point> target = testing::sample(scene, {30.0, 0.02}, 21, 0);
  const Pose2 truth{2.0, 0.5, 0.7};
  const std::vector<avm_point> source = testing::frame(scene, {30.0, 0.02}, truth, 22, 0.1);
  avm_pose guess = to_avm_pose({2.2, 0.3, 0.7 + 0.04}, 0.25);
  const avm_match_result one_shot = matcher.match(view(source), view(target), guess);
  matcher.set_target(view(target));
  const avm_match_result two_step = matcher.match_target(view(source), guess);
  EXPECT_EQ(std::memcmp(&one_shot, &two_step, sizeof(avm_match_result)), 0);

  Pose2 estimate;
  ASSERT_TRUE(planar_of(two_step.T_target_source, &estimate));
  const Eigen::Vector3d e = estimate.local(truth);
  EXPECT_LT(e.head<2>().norm(), 0.01);
  EXPECT_LT(std::fabs(e.z()), 1e-3);
  EXPECT_EQ(two_step.T_target_source.translation[2], 0.25);  // the guess's z
  EXPECT_EQ(two_step.T_target_source.rotation_xyzw[0], 0.0);
  EXPECT_EQ(two_step.T_target_source.rotation_xyzw[1], 0.0);
  EXPECT_EQ(two_step.converged, 1);
  EXPECT_EQ(two_step.degenerate, 0);
  EXPECT_GT(two_step.iterations, 0);
  EXPECT_GT(two_step.inlier_ratio, 0.8);
  EXPECT_GT(two_step.score, 0.8);
  EXPECT_GT(two_step.overlap_points, 1000);
  EXPECT_GT(two_step.rmse, 0.0);
  EXPECT_LT(two_step.rmse, 0.1);
  // The planar block (x, y, rz) = indices 0, 1, 5; z, rx, ry rows and columns are zero.
  const double* m = two_step.covariance.m;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const bool planar = (i == 0 || i == 1 || i == 5) && (j == 0 || j == 1 || j == 5);
      if (!planar) {
        EXPECT_EQ(m[6 * i + j], 0.0) << i << "," << j;
      }
      EXPECT_EQ(m[6 * i + j], m[6 * j + i]);
    }
  }
  EXPECT_GT(m[0], 0.0);
  EXPECT_GT(m[7], 0.0);
  EXPECT_GT(m[35], 0.0);
  const double v = std::sqrt(two_step.min_eigenvector[0] * two_step.min_eigenvector[0] +
                             two_step.min_eigenvector[1] * two_step.min_eigenvector[1] +
                             two_step.min_eigenvector[2] * two_step.min_eigenvector[2]);
  EXPECT_NEAR(v, 1.0, 1e-9);
  EXPECT_GT(two_step.min_eigenvalue, 0.05);
}

TEST_P(IcpMatcherPluginTest, BadInputIsAnErrorOrANonConvergedResult) {
  const plugin::PluginInstance instance = create(GetParam());
  const auto matcher = instance.client<sdk::Matcher, avm_matcher_table>();
  const std::vector<avm_point> target =
      testing::sample(testing::garage_scene(), {30.0, 0.02}, 21, 0);
  const avm_pose identity = to_avm_pose({}, 0.0);
  auto error_of = [](auto&& body) -> std::string {
    try {
      body();
    } catch (const sdk::Error& e) {
      EXPECT_EQ(e.status(), AVM_ERROR_INVALID_ARGUMENT) << e.what();
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error_of([&] { matcher.match_target(view(target), identity); }).find("no target set"),
            std::string::npos);
  matcher.set_target(view(target));
  avm_pose nan_guess = identity;
  nan_guess.translation[0] = std::nan("");
  EXPECT_NE(error_of([&] {
              matcher.match_target(view(target), nan_guess);
            }).find("T_target_source_guess"),
            std::string::npos);
  avm_pose not_unit = identity;
  not_unit.rotation_xyzw[3] = 2.0;
  EXPECT_NE(
      error_of([&] { matcher.match_target(view(target), not_unit); }).find("T_target_source_guess"),
      std::string::npos);
  std::vector<avm_point> bad = target;
  bad[5].x = std::nanf("");
  EXPECT_NE(error_of([&] { matcher.match_target(view(bad), identity); }).find("source point 5"),
            std::string::npos);
  const std::string set_error = error_of([&] { matcher.set_target(view(bad)); });
  EXPECT_NE(set_error.find("set_target: target point 5"), std::string::npos) << set_error;
  EXPECT_NE(set_error.find("matcher '" + GetParam() + "'"), std::string::npos) << set_error;
  // Too few points: not an error, a non-converged result that keeps the guess.
  matcher.set_target(view(target));
  const std::vector<avm_point> few(target.begin(), target.begin() + 5);
  const avm_pose guess = to_avm_pose({1.0, 2.0, 0.5}, 0.0);
  const avm_match_result r = matcher.match_target(view(few), guess);
  EXPECT_EQ(r.converged, 0);
  EXPECT_EQ(r.degenerate, 1);
  EXPECT_EQ(std::memcmp(&r.T_target_source, &guess, sizeof(avm_pose)), 0);
  EXPECT_EQ(r.covariance.m[0], 1e4);
}

TEST_P(IcpMatcherPluginTest, RejectsBadParametersNamingThem) {
  const std::vector<std::pair<std::string, ParamSet>> cases = {
      {"min_correspondence_distance_m",
       ParamSet()
           .set("max_correspondence_distance_m", ParamValue::Double(0.5))
           .set("min_correspondence_distance_m", ParamValue::Double(0.8))},
      {"class_weights", ParamSet().set("class_weights", ParamValue::Array({0, 1.0}, 1, 2))},
      {"class_weights", ParamSet().set("class_weights", ParamValue::Array({3, 0.0}, 1, 2))},
      {"robust_loss", ParamSet().set("robust_loss", ParamValue::Enum("tukey"))},
      {"max_iterations", ParamSet().set("max_iterations", ParamValue::Int(0))},
      {"degeneracy_threshold", ParamSet().set("degeneracy_threshold", ParamValue::Double(2.0))}};
  for (const auto& [key, params] : cases) {
    const std::string what = create_error(GetParam(), params);
    EXPECT_NE(what.find("'" + key + "'"), std::string::npos) << key << ": " << what;
  }
  // Every parameter reaches the options: a valid non-default set creates.
  const ParamSet valid = ParamSet()
                             .set("robust_loss", ParamValue::Enum("cauchy"))
                             .set("class_weights", ParamValue::Array({1, 1.0, 2, 2.0}, 2, 2))
                             .set("min_points", ParamValue::Int(10));
  EXPECT_EQ(create_error(GetParam(), valid), "");
}

INSTANTIATE_TEST_SUITE_P(Plugins, IcpMatcherPluginTest, ::testing::Values("icp_point", "icp_line"),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           return param.param;
                         });

}  // namespace
}  // namespace avm::matchers
