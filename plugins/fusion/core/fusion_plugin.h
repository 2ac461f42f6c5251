// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The thin plugin side of a fusion mode: a FusionModePlugin (sdk estimation_families.h, ABI 0.4)
// that forwards every entry to a FusionEstimator built by the derived plugin's constructor
// from its parameters and the rig. Exceptions (sdk::Error with the estimator's messages) turn
// into status + message at the boundary in the SDK's trampolines.
#ifndef AVM_PLUGINS_FUSION_CORE_FUSION_PLUGIN_H_
#define AVM_PLUGINS_FUSION_CORE_FUSION_PLUGIN_H_

#include <memory>

#include "avm/sdk/sdk.h"
#include "plugins/fusion/core/fusion_estimator.h"

namespace avm::fusion {

class FusionModeAdapter : public sdk::FusionModePlugin {
 public:
  using sdk::FusionModePlugin::FusionModePlugin;

  uint32_t required_sensors() const override { return estimator_->required_sensors(); }
  void add_imu(const avm_imu_sample& sample) override { estimator_->add_imu(sample); }
  void add_wheels(const avm_wheel_sample& sample) override { estimator_->add_wheels(sample); }
  avm_stamped_pose predict(int64_t stamp_ns) override { return estimator_->predict(stamp_ns); }
  void correct(const avm_stamped_pose& measured) override { estimator_->correct(measured); }
  avm_preintegration preintegrate(int64_t from_ns, int64_t to_ns) override {
    return estimator_->preintegrate(from_ns, to_ns);
  }
  avm_fusion_state state() const override { return estimator_->state(); }

 protected:
  std::unique_ptr<FusionEstimator> estimator_;
};

}  // namespace avm::fusion

#endif  // AVM_PLUGINS_FUSION_CORE_FUSION_PLUGIN_H_
