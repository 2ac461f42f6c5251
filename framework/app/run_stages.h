// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Which stages of the pipeline (DESIGN.md §1) a configuration can run today, for the one line
// `avm-slam run` ends with until every stage exists.
#ifndef AVM_FRAMEWORK_APP_RUN_STAGES_H_
#define AVM_FRAMEWORK_APP_RUN_STAGES_H_

#include <string>
#include <vector>

#include "framework/config/config.h"

namespace avm::app {

// In pipeline order: each plugin slot left empty ("source (plugin slot source is empty)") and
// each kernel stage that has no implementation yet.
std::vector<std::string> stages_not_built(const config::Config& config);

std::string join(const std::vector<std::string>& items);

}  // namespace avm::app

#endif  // AVM_FRAMEWORK_APP_RUN_STAGES_H_
