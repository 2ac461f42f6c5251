// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// One fixed, deterministic workload per plugin family, for the conformance suite: it drives an
// instance through its family's table and serializes every output into bytes, so that two
// instances (or two runs) can be compared for identical output on identical input.
#ifndef AVM_TESTS_CONFORMANCE_FAMILY_EXERCISE_H_
#define AVM_TESTS_CONFORMANCE_FAMILY_EXERCISE_H_

#include <optional>
#include <string>

#include "avm/sdk/rig.h"
#include "framework/plugin/plugin_instance.h"

namespace avm::conformance {

// The serialized outputs, or nullopt when the family has no exercise yet. Images are sized by
// `rig` (the one the instance was created with): the BEV's size, each camera's size. Throws
// sdk::Error when a call fails; adds gtest failures for broken family identities (e.g. a camera
// model whose unproject does not invert project).
std::optional<std::string> exercise(const plugin::PluginInstance& instance, const sdk::Rig& rig);

}  // namespace avm::conformance

#endif  // AVM_TESTS_CONFORMANCE_FAMILY_EXERCISE_H_
