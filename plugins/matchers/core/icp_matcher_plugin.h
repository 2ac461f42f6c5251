// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The semantic ICP matcher plugins' shared body (sdk MatcherPlugin, abi.h avm_matcher_table):
// `icp_point` and `icp_line` differ only in IcpVariant (semantic_icp.h). Each library's .cpp
// derives from IcpMatcherPlugin with its variant and registers it.
//
// Contract (ABI 0.4):
//   set_target    copies the target cloud (points in the target frame, e.g. `odom` or a
//                 submap's frame) and builds its per-class KD-trees and local lines.
//   match_target  registers a source cloud (points in base_link) against it from the guess
//                 T_target_source; match() = set_target + match_target.
// The result (avm_match_result): T_target_source with the guess's z and no roll or pitch
// (floor points observe x, y, yaw only); covariance 6x6 row-major, right perturbation, the
// (x, y, rz) block filled (indices 0, 1, 5), z, rx, ry rows and columns zero; converged,
// iterations, rmse [m], inlier_ratio, score (match_score.h), min_eigenvalue / min_eigenvector
// of the scaled information over (x, y, L·rz) with L = characteristic_length_m
// (semantic_icp.h), degenerate, overlap_points.
// Bad input: match_target before any set_target, a non-finite guess or point, a negative weight,
// a guess whose quaternion is not unit → AVM_ERROR_INVALID_ARGUMENT naming it. Too few points
// or inliers (min_points) → a non-converged result keeping the guess, covariance diag(10⁴)
// in the planar block, and a warning logged with the reason. Single-threaded.
#ifndef AVM_PLUGINS_MATCHERS_CORE_ICP_MATCHER_PLUGIN_H_
#define AVM_PLUGINS_MATCHERS_CORE_ICP_MATCHER_PLUGIN_H_

#include <vector>

#include "avm/sdk/estimation_families.h"
#include "avm/sdk/plugin.h"
#include "plugins/matchers/core/icp_options.h"
#include "plugins/matchers/core/semantic_icp.h"

namespace avm::matchers {

// Name, description and parameters (every IcpOptions field) of the variant's plugin.
sdk::PluginInfo icp_plugin_info(IcpVariant variant);

// IcpOptions from validated parameters; throws sdk::Error(AVM_ERROR_INVALID_ARGUMENT) with every
// cross-parameter problem, each naming its key.
IcpOptions icp_options_from(const sdk::Params& params, IcpVariant variant);

// The planar result as the ABI carries it; z is the guess's.
avm_match_result to_match_result(const IcpResult& result, double z);

class IcpMatcherPlugin : public sdk::MatcherPlugin {
 public:
  IcpMatcherPlugin(const sdk::PluginContext& context, IcpVariant variant);

  void set_target(const avm_point_cloud_view& target) override;
  avm_match_result match_target(const avm_point_cloud_view& source,
                                const avm_pose& T_target_source_guess) override;

 private:
  const char* name_;
  SemanticIcp icp_;
};

}  // namespace avm::matchers

#endif  // AVM_PLUGINS_MATCHERS_CORE_ICP_MATCHER_PLUGIN_H_
