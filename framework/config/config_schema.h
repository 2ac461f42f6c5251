// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The keys of a run configuration (config_version 1): names, types, defaults, ranges, units
// and one-line docs, declared with sdk::ParamSpec like a plugin's parameters. The defaults
// are those of config.h's structs. docs/configuration.md documents every key; a test checks
// that it names each one.
#ifndef AVM_FRAMEWORK_CONFIG_CONFIG_SCHEMA_H_
#define AVM_FRAMEWORK_CONFIG_CONFIG_SCHEMA_H_

#include "framework/config/schema.h"

namespace avm::config {

// The root section. Built once; thread-safe.
const Field& config_schema();

}  // namespace avm::config

#endif  // AVM_FRAMEWORK_CONFIG_CONFIG_SCHEMA_H_
