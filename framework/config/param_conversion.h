// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// YAML node → sdk::ParamValue, typed by a declared ParamSpec (or inferred where no spec is
// known), with the messages a user sees when the node does not fit.
//
// By spec type:
//   bool          true / false (YAML 1.2 spellings; not yes/no)
//   integer       a plain decimal integer within int64
//   double        a plain integer or float; 2 becomes 2.0
//   string, enum  any scalar (null reads as ""); enum values checked against the spec
//   path          any scalar; resolving it is the caller's (validator.h)
//   double array  a flat list (reshaped to the spec's columns) or a list of rows
//   string list   a list of scalars
// Range, enum and shape are then checked by sdk::check_param_value, so the kernel and the
// plugins apply one rule set; arrays with a declared range are also checked element-wise.
#ifndef AVM_FRAMEWORK_CONFIG_PARAM_CONVERSION_H_
#define AVM_FRAMEWORK_CONFIG_PARAM_CONVERSION_H_

#include <optional>
#include <string>
#include <vector>

#include "avm/sdk/params.h"
#include "framework/config/document.h"
#include "framework/config/problem.h"

namespace avm::config {

// The value, or nullopt after appending every problem (located at the node, keyed by
// `key_path`; array elements as key_path[i] or key_path[i][j]).
std::optional<sdk::ParamValue> convert_value(const sdk::ParamSpec& spec, const DocNode& node,
                                             const std::string& key_path,
                                             std::vector<Problem>* problems);

// For parameters of a plugin whose schema is not known: plain scalars by their YAML 1.2 form
// (bool, integer, double, else string), quoted ones as strings, a list of numbers (or of rows
// of numbers) as a double array, a list of scalars as a string list.
std::optional<sdk::ParamValue> infer_value(const DocNode& node, const std::string& key_path,
                                           std::vector<Problem>* problems);

bool same_value(const sdk::ParamValue& a, const sdk::ParamValue& b);
// Same names in the same order with the same values.
bool same_params(const sdk::ParamSet& a, const sdk::ParamSet& b);

}  // namespace avm::config

#endif  // AVM_FRAMEWORK_CONFIG_PARAM_CONVERSION_H_
