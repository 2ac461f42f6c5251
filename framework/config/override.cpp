// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/override.h"

#include <utility>

#include "framework/config/nearest_name.h"
#include "framework/config/scalar_syntax.h"

namespace avm::config {
namespace {

struct Segment {
  std::string key;         // a key, or the text of an index
  bool bracketed = false;  // written [i]: an index only
  size_t offset = 0;       // where it starts in the path (for the rest-is-one-key case)
};

// "a.b[2].c" → a, b, [2], c. Empty on a malformed path.
std::vector<Segment> split_path(const std::string& path) {
  std::vector<Segment> out;
  size_t i = 0;
  while (i <= path.size()) {
    const size_t start = i;
    while (i < path.size() && path[i] != '.' && path[i] != '[') {
      ++i;
    }
    if (i == start) {
      return {};
    }
    out.push_back(Segment{path.substr(start, i - start), false, start});
    while (i < path.size() && path[i] == '[') {
      const size_t close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) {
        return {};
      }
      out.push_back(Segment{path.substr(i + 1, close - i - 1), true, i});
      i = close + 1;
    }
    if (i == path.size()) {
      break;
    }
    if (path[i] != '.') {
      return {};
    }
    ++i;
    if (i == path.size()) {
      return {};
    }
  }
  return out;
}

std::string item_names(const DocNode& list, const std::string& record_key) {
  std::vector<std::string> names;
  for (size_t i = 0; i < list.items.size(); ++i) {
    const DocNode* key = list.items[i].find(record_key);
    names.push_back(key != nullptr && key->is_scalar() ? key->scalar : std::to_string(i));
  }
  return join_names(names);
}

}  // namespace

std::optional<Override> parse_override(const std::string& text, std::vector<Problem>* problems,
                                       size_t order) {
  Override ov;
  ov.origin.override_text = "--set " + text;
  ov.origin.override_order = order;
  const size_t eq = text.find('=');
  if (eq == std::string::npos) {
    problems->push_back(Problem{ov.origin, "", "expected key.path=value"});
    return std::nullopt;
  }
  ov.path = text.substr(0, eq);
  ov.origin.override_key = ov.path;
  if (split_path(ov.path).empty()) {
    problems->push_back(
        Problem{ov.origin, "",
                "expected key.path=value with keys separated by '.', got \"" + ov.path + "\""});
    return std::nullopt;
  }
  try {
    ov.value = parse_override_value(text.substr(eq + 1), ov.origin);
  } catch (const ConfigError& e) {
    problems->insert(problems->end(), e.problems().begin(), e.problems().end());
    return std::nullopt;
  }
  return ov;
}

void apply_override(const Override& ov, const Field& schema, DocNode* root,
                    std::vector<Problem>* problems) {
  const std::vector<Segment> segments = split_path(ov.path);
  const auto fail = [&](const std::string& message) {
    problems->push_back(Problem{ov.origin, ov.path, message});
  };
  if (segments.empty()) {
    fail("expected a key path with keys separated by '.'");
    return;
  }
  DocNode* node = root;
  const Field* field = &schema;  // describes `node` (for a record list: the list or its items)
  bool at_list = false;
  std::string walked;
  for (size_t k = 0; k < segments.size(); ++k) {
    const Segment& s = segments[k];
    const bool last = k + 1 == segments.size();
    if (field != nullptr && field->kind == FieldKind::kFreeMap) {
      // Below a map of free keys the rest of the path is one key.
      const std::string rest = ov.path.substr(s.offset);
      if (node->is_null()) {
        *node = DocNode::Map(ov.origin);
      }
      if (!node->is_map()) {
        return fail(walked + " is " + describe_node(*node) + ", not a map");
      }
      DocNode* existing = node->find(rest);
      if (existing != nullptr) {
        *existing = ov.value;
      } else {
        node->entries.push_back(DocEntry{rest, ov.origin, ov.value});
      }
      return;
    }
    if (node->is_null() && at_list) {
      // An absent list of records: its default is what the override edits.
      if (field->default_yaml.empty()) {
        return fail("no item \"" + s.key + "\" in " + walked);
      }
      *node = parse_document(field->default_yaml, "<default>");
    }
    if (node->is_null() && !s.bracketed) {
      *node = DocNode::Map(ov.origin);
    }
    if (node->is_sequence()) {
      const std::string record_key = field != nullptr ? field->record_key : "name";
      std::optional<size_t> index;
      for (size_t i = 0; i < node->items.size() && !s.bracketed; ++i) {
        const DocNode* key = node->items[i].find(record_key);
        if (key != nullptr && key->is_scalar() && key->scalar == s.key) {
          index = i;
        }
      }
      if (!index) {
        const auto n = parse_yaml_int(s.key);
        if (n && *n >= 0 && static_cast<size_t>(*n) < node->items.size()) {
          index = static_cast<size_t>(*n);
        }
      }
      if (!index) {
        return fail("no item \"" + s.key + "\" in " + walked +
                    " (items: " + item_names(*node, record_key) + ")");
      }
      walked += "[" + std::to_string(*index) + "]";
      if (last) {
        node->items[*index] = ov.value;
        return;
      }
      node = &node->items[*index];
      at_list = false;
      continue;
    }
    if (s.bracketed) {
      return fail(walked + " is " + describe_node(*node) + ", not a list");
    }
    if (!node->is_map()) {
      return fail((walked.empty() ? "the document" : walked) + " is " + describe_node(*node) +
                  ", not a map");
    }
    walked += (walked.empty() ? "" : ".") + s.key;
    DocNode* child = node->find(s.key);
    if (child == nullptr) {
      node->entries.push_back(DocEntry{s.key, ov.origin, DocNode()});
      child = &node->entries.back().value;
      child->location = ov.origin;
    }
    if (last) {
      *child = ov.value;
      return;
    }
    node = child;
    const Field* next = field != nullptr && !at_list ? field->child(s.key) : nullptr;
    field =
        next != nullptr && (next->kind == FieldKind::kSection ||
                            next->kind == FieldKind::kRecords || next->kind == FieldKind::kFreeMap)
            ? next
            : nullptr;
    at_list = field != nullptr && field->kind == FieldKind::kRecords;
  }
}

}  // namespace avm::config
