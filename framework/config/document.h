// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// A parsed YAML document that remembers where each node came from.
//
// yaml-cpp parses; this tree keeps, per node, its file position or the override that set it,
// so that every problem found later names its origin. Validation (validator.h) turns a raw
// tree into an effective one: leaves then carry a typed sdk::ParamValue and missing keys are
// filled with their defaults (marked `defaulted`).
#ifndef AVM_FRAMEWORK_CONFIG_DOCUMENT_H_
#define AVM_FRAMEWORK_CONFIG_DOCUMENT_H_

#include <optional>
#include <string>
#include <vector>

#include "avm/sdk/params.h"
#include "framework/config/problem.h"

namespace avm::config {

struct DocEntry;

struct DocNode {
  enum class Kind { kNull, kScalar, kSequence, kMap };

  Kind kind = Kind::kNull;
  std::string scalar;             // kScalar: the text as written (without quotes)
  bool quoted = false;            // kScalar: quoted or tagged, so always a string
  std::vector<DocNode> items;     // kSequence
  std::vector<DocEntry> entries;  // kMap, in document order (duplicates kept, reported later)
  Location location;

  // Set by validation on leaves: the value typed by its declared spec (or inferred).
  std::optional<sdk::ParamValue> value;
  bool typed_by_spec = false;  // value's type and shape came from a declared spec
  bool defaulted = false;      // filled in from a default, not given

  bool is_map() const { return kind == Kind::kMap; }
  bool is_sequence() const { return kind == Kind::kSequence; }
  bool is_scalar() const { return kind == Kind::kScalar; }
  bool is_null() const { return kind == Kind::kNull; }

  // The first entry with this key, or null (maps only).
  const DocNode* find(const std::string& key) const;
  DocNode* find(const std::string& key);
  // The value under `key`; throws std::out_of_range naming the key when absent.
  const DocNode& at(const std::string& key) const;

  static DocNode Map(Location location);
  static DocNode Sequence(Location location);
  static DocNode Scalar(std::string text, bool quoted, Location location);
};

struct DocEntry {
  std::string key;
  Location key_location;
  DocNode value;
};

// "a map", "a list", "nothing" or the scalar quoted ("\"abc\""), for "got ..." in messages.
std::string describe_node(const DocNode& node);

// Parses YAML text. `file` names the text in locations. A syntax error throws ConfigError
// with one problem at the error's position ("file:3:7: YAML syntax error: ...").
DocNode parse_document(const std::string& text, const std::string& file);

// Parses an override's value (a YAML scalar, flow sequence or flow map); every node gets
// `origin` as its location. Throws ConfigError located at `origin` on a syntax error.
DocNode parse_override_value(const std::string& text, const Location& origin);

// Gives every node of the subtree (and every map key) this location.
void relocate(DocNode* node, const Location& location);

// Same structure and scalars (locations and validation marks ignored).
bool same_content(const DocNode& a, const DocNode& b);

}  // namespace avm::config

#endif  // AVM_FRAMEWORK_CONFIG_DOCUMENT_H_
