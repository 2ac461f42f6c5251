// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Which stages of the pipeline (DESIGN.md §1) a configuration leaves out, for the one line
// `avm-slam run` ends with. Every stage is built; a run leaves one out when its plugin slot is
// empty or its switch is off.
#ifndef AVM_FRAMEWORK_APP_RUN_STAGES_H_
#define AVM_FRAMEWORK_APP_RUN_STAGES_H_

#include <string>
#include <vector>

#include "framework/config/config.h"

namespace avm::app {

// In pipeline order, with why: each plugin slot left empty ("loop detection (no plugin
// configured)") and each kernel stage switched off ("DDS output (output.dds.enabled: false)").
std::vector<std::string> stages_not_run(const config::Config& config);

std::string join(const std::vector<std::string>& items);

// The line a run ends with: "avm-slam run: stages not run: ..." or "avm-slam run: every
// pipeline stage ran".
std::string stages_line(const std::vector<std::string>& not_run);

}  // namespace avm::app

#endif  // AVM_FRAMEWORK_APP_RUN_STAGES_H_
