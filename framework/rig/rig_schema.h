// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The keys of a rig file (rig_version 1), declared like the configuration's (config/schema.h);
// defaults are those of rig.h and bev_geometry.h. docs/rig.md documents every key; a test
// checks that it names each one.
#ifndef AVM_FRAMEWORK_RIG_RIG_SCHEMA_H_
#define AVM_FRAMEWORK_RIG_RIG_SCHEMA_H_

#include "framework/config/schema.h"

namespace avm::rig {

// The root section. Built once; thread-safe.
const config::Field& rig_schema();

}  // namespace avm::rig

#endif  // AVM_FRAMEWORK_RIG_RIG_SCHEMA_H_
