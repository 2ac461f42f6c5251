// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The wiring an integrator writes, in the small, for the runtime tests: test_sensor_source →
// sdk_event_source → OfflineExecutor → (InitializationGate, test_fusion_mode) → a predicted
// T_odom_base at every image once initialized. Ground truth is collected for the accuracy
// checks only (in the pipeline only framework/eval reads it).
#ifndef AVM_TESTS_FRAMEWORK_RUNTIME_ODOMETRY_DRIVE_H_
#define AVM_TESTS_FRAMEWORK_RUNTIME_ODOMETRY_DRIVE_H_

#include <optional>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"
#include "framework/runtime/data_clock.h"
#include "framework/runtime/event_source.h"
#include "framework/runtime/initialization_gate.h"
#include "framework/runtime/offline_executor.h"
#include "runtime_test_support.h"

namespace avm::runtime::testing {

// Routes each dispatched event: the gate sees every event first; motion samples always go to
// the fusion mode; an image asks for the pose at its stamp once the gate has initialized.
class OdometryConsumer : public EventConsumer {
 public:
  OdometryConsumer(const sdk::FusionMode& fusion, InitializationGate* gate)
      : fusion_(fusion), gate_(gate) {}

  void consume(const SensorEvent& event) override {
    dispatched.push_back({event.sensor, event.stamp_ns});
    gate_->observe(event);
    switch (event.sensor) {
      case Sensor::kImu:
        fusion_.add_imu(event.imu);
        break;
      case Sensor::kWheels:
        fusion_.add_wheels(event.wheels);
        break;
      case Sensor::kCameras:
      case Sensor::kBev:
        if (gate_->initialized()) {
          predicted.push_back(fusion_.predict(event.stamp_ns));
        }
        break;
      case Sensor::kGroundTruth:
        truth.push_back(event.ground_truth);
        break;
      case Sensor::kTruthImages:
        break;
    }
  }

  std::vector<Dispatched> dispatched;
  std::vector<avm_stamped_pose> predicted;  // T_odom_base at the images after initialization
  std::vector<avm_stamped_pose> truth;      // T_world_base at every image

 private:
  sdk::FusionMode fusion_;
  InitializationGate* gate_;
};

struct DriveResult {
  RunSummary summary;
  std::optional<int64_t> initialized_at_ns;
  std::vector<Dispatched> dispatched;
  std::vector<avm_stamped_pose> predicted;
  std::vector<avm_stamped_pose> truth;
};

// Runs one drive; InitializationError (and any other failure) propagates. `dispatched_out`,
// when given, receives the dispatched sequence, also when the run threw.
inline DriveResult drive(const sdk::ParamSet& source_params, const std::string& mode,
                         const InitializationOptions& init = {},
                         std::vector<Dispatched>* dispatched_out = nullptr) {
  DataClock clock;
  plugin::InstanceOptions options;
  options.clock = clock.function();
  const plugin::PluginInstance source =
      runtime_plugins().create(AVM_FAMILY_SOURCE, "test_sensor_source", source_params, options);
  const plugin::PluginInstance fusion =
      runtime_plugins().create(AVM_FAMILY_FUSION_MODE, "test_fusion_mode",
                               sdk::ParamSet().set("mode", sdk::ParamValue::Enum(mode)), options);
  const auto fusion_client = fusion.client<sdk::FusionMode, avm_fusion_mode_table>();
  InitializationGate gate(mode, fusion_client.required_sensors(), init);
  OdometryConsumer consumer(fusion_client, &gate);
  DriveResult result;
  try {
    result.summary =
        OfflineExecutor({}, &clock)
            .run(sdk_event_source(source.client<sdk::Source, avm_source_table>()), consumer);
    gate.finish();
  } catch (...) {
    if (dispatched_out != nullptr) {
      *dispatched_out = consumer.dispatched;
    }
    throw;
  }
  result.initialized_at_ns = gate.initialized_at_ns();
  result.dispatched = std::move(consumer.dispatched);
  result.predicted = std::move(consumer.predicted);
  result.truth = std::move(consumer.truth);
  if (dispatched_out != nullptr) {
    *dispatched_out = result.dispatched;
  }
  return result;
}

}  // namespace avm::runtime::testing

#endif  // AVM_TESTS_FRAMEWORK_RUNTIME_ODOMETRY_DRIVE_H_
