// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// `avm-slam eval-perception`: the front-end's accuracy on a source with truth images (the
// garage simulator): segmentation IoU on the flared BEV, after flare removal and on the
// flare-free BEV, over all sampled frames and the flare-heavy ones, the flare-mask IoU and the
// share of the flare gap closed (perception_evaluation.h). Prints a table; --json writes it.
#ifndef AVM_FRAMEWORK_APP_EVAL_PERCEPTION_COMMAND_H_
#define AVM_FRAMEWORK_APP_EVAL_PERCEPTION_COMMAND_H_

#include <CLI/CLI.hpp>

namespace avm::app {

void add_eval_perception_command(CLI::App& app, int* exit_code);

}  // namespace avm::app

#endif  // AVM_FRAMEWORK_APP_EVAL_PERCEPTION_COMMAND_H_
