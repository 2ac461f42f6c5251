// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// `--set a.b.c=value`: one key set from the command line (DESIGN.md §4), applied to the parsed
// document before validation, so an override is checked like the file and every problem it
// causes names it: `--set frontend.matcher.params.max_iter=abc: expected integer ..., got "abc"`.
//
// The value is read as YAML: a scalar (`0.01`, `offline`, `"01"`), a flow sequence (`[a, b]`)
// or a flow map (`{strict: true}`); an empty value is the empty string. It replaces whatever the
// path held. Path segments are keys; in a list of records a segment selects an item by its
// record key (cameras.front) or by index (classes.2, classes[2]); below a map of free keys
// (rig.overrides) the rest of the path is one key (rig.overrides.cameras.front.params.fx).
#ifndef AVM_FRAMEWORK_CONFIG_OVERRIDE_H_
#define AVM_FRAMEWORK_CONFIG_OVERRIDE_H_

#include <optional>
#include <string>
#include <vector>

#include "framework/config/document.h"
#include "framework/config/problem.h"
#include "framework/config/schema.h"

namespace avm::config {

struct Override {
  std::string path;  // "frontend.matcher.params.max_iter"
  DocNode value;     // its nodes located at `origin` (or where a config file gave them)
  Location origin;   // "--set <text>", or a file position for rig overrides from a config
};

// "a.b.c=value" (without the leading --set); `order` is its place among the overrides given.
// Nullopt after appending a problem for a text without '=', an empty or malformed key path, or
// a value that is not valid YAML.
std::optional<Override> parse_override(const std::string& text, std::vector<Problem>* problems,
                                       size_t order = 0);

// Applies `override` to `root`, following `schema` (the root section) to select record items
// and free-key maps. Missing maps on the way are created; a key the schema lacks is created
// too and then reported by validation, located at the override. A path that cannot be
// followed (through a scalar, to a missing list item) appends a problem naming the override.
void apply_override(const Override& override_value, const Field& schema, DocNode* root,
                    std::vector<Problem>* problems);

}  // namespace avm::config

#endif  // AVM_FRAMEWORK_CONFIG_OVERRIDE_H_
