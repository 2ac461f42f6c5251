// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `icp_line` matcher: frame-to-submap semantic ICP in SE(2) minimising point-to-line
// residuals against the target's local PCA lines (plugins/matchers/core/semantic_icp.h gives
// the math and why lines suit painted markings; icp_matcher_plugin.h the contract).
#include "avm/sdk/register.h"
#include "plugins/matchers/core/icp_matcher_plugin.h"

namespace {

class IcpLinePlugin final : public avm::matchers::IcpMatcherPlugin {
 public:
  explicit IcpLinePlugin(const avm::sdk::PluginContext& context)
      : IcpMatcherPlugin(context, avm::matchers::IcpVariant::kPointToLine) {}
  static avm::sdk::PluginInfo info() {
    return avm::matchers::icp_plugin_info(avm::matchers::IcpVariant::kPointToLine);
  }
};

}  // namespace

AVM_REGISTER_PLUGIN(IcpLinePlugin)
