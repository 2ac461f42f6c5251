// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#ifndef AVM_FRAMEWORK_APP_EXIT_CODES_H_
#define AVM_FRAMEWORK_APP_EXIT_CODES_H_

namespace avm::app {

// The exit codes of every avm-slam subcommand. CLI11's own codes (≥ 100) map onto kUsage.
inline constexpr int kSuccess = 0;
inline constexpr int kRuntimeFailure = 1;
inline constexpr int kUsage = 2;  // bad command line or configuration

}  // namespace avm::app

#endif  // AVM_FRAMEWORK_APP_EXIT_CODES_H_
