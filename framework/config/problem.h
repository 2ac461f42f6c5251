// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Where a configuration value came from, and one problem with it (DESIGN.md §4).
//
// A problem reads `file:line:col: key.path: message`, the message saying what was expected:
//   configs/x.yaml:12:14: frontend.matcher.params.max_iter: expected integer in [1, 1000], got
//   "abc"
// A value given by an override is located by the override instead of a file position:
//   --set frontend.matcher.params.max_iter=abc: expected integer in [1, 1000], got "abc"
// Lines and columns are 1-based; 0 means unknown (a default, which has no position).
#ifndef AVM_FRAMEWORK_CONFIG_PROBLEM_H_
#define AVM_FRAMEWORK_CONFIG_PROBLEM_H_

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace avm::config {

struct Location {
  std::string file;           // as messages show it: "configs/x.yaml", "<built-in>/configs/..."
  int line = 0;               // 1-based; 0 = no position (a default)
  int column = 0;             // 1-based
  std::string override_text;  // non-empty: given by this override ("--set a.b=1")
  std::string override_key;   // the key path that override sets ("a.b")
  size_t override_order = 0;  // the override's place among those given, for sorting

  bool from_override() const { return !override_text.empty(); }
  bool known() const { return from_override() || !file.empty(); }
  // "configs/x.yaml:12:14", "configs/x.yaml", "--set a.b=1" or "".
  std::string to_string() const;
};

struct Problem {
  Location where;
  std::string key_path;  // "runtime.strict", "cameras.front.params.fx"; empty for the file
  std::string message;   // what was expected and what was found

  // `where: key_path: message`; an override's own key path is not repeated.
  std::string to_string() const;
};

// Sorts problems into reading order: by file position, then those of overrides in the order
// the overrides were given. Stable, so problems at one place keep the order they were found in.
void sort_problems(std::vector<Problem>* problems);

// Thrown by the loaders with every problem found; what() is one problem per line.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<Problem> problems);
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

}  // namespace avm::config

#endif  // AVM_FRAMEWORK_CONFIG_PROBLEM_H_
