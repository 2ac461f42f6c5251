// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/matchers/core/icp_matcher_plugin.h"

#include <stdexcept>
#include <string>

namespace avm::matchers {
namespace {

using sdk::ParamSpec;

const char* plugin_name(IcpVariant variant) {
  return variant == IcpVariant::kPointToPoint ? "icp_point" : "icp_line";
}

std::vector<double> class_weight_rows(const std::array<double, 256>& weights) {
  std::vector<double> rows;
  for (size_t c = 0; c < weights.size(); ++c) {
    if (weights[c] != 0.0) {
      rows.push_back(static_cast<double>(c));
      rows.push_back(weights[c]);
    }
  }
  return rows;
}

}  // namespace

sdk::PluginInfo icp_plugin_info(IcpVariant variant) {
  const IcpOptions d = defaults_for(variant);
  const bool point = variant == IcpVariant::kPointToPoint;
  return {
      plugin_name(variant),
      "0.1.0",
      point ? "semantic ICP in SE(2), point-to-point, class-aware, robust, degeneracy-aware"
            : "semantic ICP in SE(2), point-to-line (local PCA lines), class-aware, robust, "
              "degeneracy-aware",
      {ParamSpec::Int("max_iterations", d.max_iterations, "", "Gauss-Newton iterations at most")
           .range(1, 1000),
       ParamSpec::Double("max_correspondence_distance_m", d.max_correspondence_distance_m, "m",
                         "first (coarse) correspondence gate")
           .range(1e-3, 100.0),
       ParamSpec::Double("min_correspondence_distance_m", d.min_correspondence_distance_m, "m",
                         "final (fine) correspondence gate, <= the coarse one")
           .range(1e-3, 100.0),
       ParamSpec::Double("correspondence_distance_decay", d.correspondence_distance_decay, "",
                         "gate factor per iteration, coarse to fine (1: constant gate)")
           .range(0.01, 1.0),
       ParamSpec::Double("translation_tolerance_m", d.translation_tolerance_m, "m",
                         "converged when an update at the fine gate moves less")
           .range(1e-9, 1.0),
       ParamSpec::Double("rotation_tolerance_rad", d.rotation_tolerance_rad, "rad",
                         "and turns less than this")
           .range(1e-9, 1.0),
       ParamSpec::Enum("robust_loss", "huber", {"huber", "cauchy"},
                       "robust loss of the residual norm (IRLS)"),
       ParamSpec::Double("robust_scale_m", d.robust_scale_m, "m", "the robust loss's scale k")
           .range(1e-4, 10.0),
       ParamSpec::Double("line_radius_m", d.line_radius_m, "m",
                         "target local lines: PCA of same-class neighbours within this radius")
           .range(0.01, 10.0),
       ParamSpec::Double("line_max_eigen_ratio", d.line_max_eigen_ratio, "",
                         "a neighbourhood is a line when lambda_min/lambda_max <= this")
           .range(1e-4, 0.99),
       ParamSpec::Double("characteristic_length_m", d.characteristic_length_m, "m",
                         "L: the information is analysed over (x, y, L*yaw)")
           .range(0.01, 100.0),
       ParamSpec::Double("degeneracy_threshold", d.degeneracy_threshold, "",
                         "min eigenvalue of the scaled information per unit weight below which "
                         "a direction is degenerate (the guess is kept along it)")
           .range(0.0, 1.0),
       ParamSpec::Double("covariance_scale", d.covariance_scale, "",
                         "factor on the reported covariance (the NEES calibration)")
           .range(0.01, 100.0),
       ParamSpec::Int("min_points", d.min_points, "",
                      "source points, target points and final inliers at least")
           .range(3, 100000000),
       ParamSpec::Double("overlap_radius_m", d.overlap_radius_m, "m",
                         "score footprint: target points within this of a source point")
           .range(0.1, 100.0),
       ParamSpec::Array("class_weights", -1, 2, class_weight_rows(d.class_weights), "",
                        "score weights, rows (class_id 1..254, weight >= 0); absent classes 0")}};
}

IcpOptions icp_options_from(const sdk::Params& params, IcpVariant variant) {
  IcpOptions o;
  o.variant = variant;
  o.max_iterations = static_cast<int>(params.get_int("max_iterations"));
  o.max_correspondence_distance_m = params.get_double("max_correspondence_distance_m");
  o.min_correspondence_distance_m = params.get_double("min_correspondence_distance_m");
  o.correspondence_distance_decay = params.get_double("correspondence_distance_decay");
  o.translation_tolerance_m = params.get_double("translation_tolerance_m");
  o.rotation_tolerance_rad = params.get_double("rotation_tolerance_rad");
  o.robust_loss =
      params.get_string("robust_loss") == "cauchy" ? RobustLoss::kCauchy : RobustLoss::kHuber;
  o.robust_scale_m = params.get_double("robust_scale_m");
  o.line_radius_m = params.get_double("line_radius_m");
  o.line_max_eigen_ratio = params.get_double("line_max_eigen_ratio");
  o.characteristic_length_m = params.get_double("characteristic_length_m");
  o.degeneracy_threshold = params.get_double("degeneracy_threshold");
  o.covariance_scale = params.get_double("covariance_scale");
  o.min_points = static_cast<int>(params.get_int("min_points"));
  o.overlap_radius_m = params.get_double("overlap_radius_m");
  std::vector<std::string> problems;
  class_weights_from_rows(params.get_array("class_weights"), &o.class_weights, &problems);
  for (const std::string& p : validate_icp_options(o)) {
    problems.push_back(p);
  }
  if (!problems.empty()) {
    std::string message = std::string("matcher '") + plugin_name(variant) + "': ";
    for (size_t i = 0; i < problems.size(); ++i) {
      message += (i ? "; " : "") + problems[i];
    }
    throw sdk::invalid_argument(message);
  }
  return o;
}

avm_match_result to_match_result(const IcpResult& r, double z) {
  avm_match_result out{};
  out.T_target_source = to_avm_pose(r.T_target_source, z);
  const int index[3] = {0, 1, 5};  // x, y, rz in (x, y, z, rx, ry, rz)
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      out.covariance.m[6 * index[i] + index[j]] = r.covariance(i, j);
    }
  }
  out.converged = r.converged ? 1 : 0;
  out.iterations = r.iterations;
  out.rmse = r.rmse;
  out.inlier_ratio = r.inlier_ratio;
  out.score = r.score;
  out.min_eigenvalue = r.min_eigenvalue;
  for (int i = 0; i < 3; ++i) {
    out.min_eigenvector[i] = r.min_eigenvector(i);
  }
  out.degenerate = r.degenerate ? 1 : 0;
  out.overlap_points = r.overlap_points;
  return out;
}

IcpMatcherPlugin::IcpMatcherPlugin(const sdk::PluginContext& context, IcpVariant variant)
    : MatcherPlugin(context),
      name_(plugin_name(variant)),
      icp_(icp_options_from(context.params(), variant)) {}

void IcpMatcherPlugin::set_target(const avm_point_cloud_view& target) {
  try {
    icp_.set_target(target.points, target.count);
  } catch (const std::invalid_argument& e) {
    throw sdk::invalid_argument(std::string("matcher '") + name_ + "': set_target: " + e.what());
  }
}

avm_match_result IcpMatcherPlugin::match_target(const avm_point_cloud_view& source,
                                                const avm_pose& T_target_source_guess) {
  const std::string who = std::string("matcher '") + name_ + "': ";
  Pose2 guess;
  if (!planar_of(T_target_source_guess, &guess)) {
    throw sdk::invalid_argument(who + "T_target_source_guess is not finite or its quaternion is " +
                                "not unit");
  }
  IcpResult result;
  try {
    result = icp_.match(source.points, source.count, guess);
  } catch (const std::invalid_argument& e) {
    throw sdk::invalid_argument(who + e.what());
  }
  if (!result.failure.empty()) {
    // A debug line: callers see `converged` = 0 and count the frames (a tracker meets bare
    // floor often), so a warning per frame would only be noise.
    host().debug(who + "source stamp " + std::to_string(source.stamp_ns) +
                " ns not registered: " + result.failure);
  }
  return to_match_result(result, T_target_source_guess.translation[2]);
}

}  // namespace avm::matchers
