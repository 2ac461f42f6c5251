// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `icp_point` matcher: frame-to-submap semantic ICP in SE(2) minimising point-to-point
// residuals (plugins/matchers/core/semantic_icp.h gives the math, icp_matcher_plugin.h the
// contract). Its covariance and degeneracy use the point-to-line information, like icp_line's.
#include "avm/sdk/register.h"
#include "plugins/matchers/core/icp_matcher_plugin.h"

namespace {

class IcpPointPlugin final : public avm::matchers::IcpMatcherPlugin {
 public:
  explicit IcpPointPlugin(const avm::sdk::PluginContext& context)
      : IcpMatcherPlugin(context, avm::matchers::IcpVariant::kPointToPoint) {}
  static avm::sdk::PluginInfo info() {
    return avm::matchers::icp_plugin_info(avm::matchers::IcpVariant::kPointToPoint);
  }
};

}  // namespace

AVM_REGISTER_PLUGIN(IcpPointPlugin)
