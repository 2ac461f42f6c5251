// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/document.h"

#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <utility>

#include "framework/config/scalar_syntax.h"

namespace avm::config {
namespace {

Location at_mark(const YAML::Mark& mark, const std::string& file) {
  Location l;
  l.file = file;
  // yaml-cpp counts from 0 and gives -1 for nodes without a position.
  l.line = mark.line >= 0 ? mark.line + 1 : 0;
  l.column = mark.column >= 0 ? mark.column + 1 : 0;
  return l;
}

// `fallback` locates nodes yaml-cpp gives no useful mark: an empty value (`key:`) is marked
// where the next token starts, so it takes its key's position instead.
DocNode convert(const YAML::Node& node, const std::string& file, const Location& fallback,
                const Location* fixed) {
  const auto here = [&](const YAML::Node& n) {
    if (fixed != nullptr) {
      return *fixed;
    }
    return n.IsNull() || n.Mark().line < 0 ? fallback : at_mark(n.Mark(), file);
  };
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      // Tag "?" is a plain scalar; "!" a quoted one; anything else an explicit tag (!!str 5).
      return DocNode::Scalar(node.Scalar(), node.Tag() != "?", here(node));
    case YAML::NodeType::Sequence: {
      DocNode seq = DocNode::Sequence(here(node));
      for (const auto& item : node) {
        seq.items.push_back(convert(item, file, seq.location, fixed));
      }
      return seq;
    }
    case YAML::NodeType::Map: {
      DocNode map = DocNode::Map(here(node));
      for (auto it = node.begin(); it != node.end(); ++it) {
        DocEntry entry;
        entry.key = it->first.IsScalar() ? it->first.Scalar() : "?";
        entry.key_location = fixed != nullptr ? *fixed : at_mark(it->first.Mark(), file);
        entry.value = convert(it->second, file, entry.key_location, fixed);
        map.entries.push_back(std::move(entry));
      }
      return map;
    }
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      break;
  }
  DocNode null;
  null.location = here(node);
  return null;
}

}  // namespace

const DocNode* DocNode::find(const std::string& key) const {
  for (const auto& e : entries) {
    if (e.key == key) {
      return &e.value;
    }
  }
  return nullptr;
}

DocNode* DocNode::find(const std::string& key) {
  for (auto& e : entries) {
    if (e.key == key) {
      return &e.value;
    }
  }
  return nullptr;
}

const DocNode& DocNode::at(const std::string& key) const {
  const DocNode* node = find(key);
  if (node == nullptr) {
    throw std::out_of_range("no key '" + key + "'");
  }
  return *node;
}

DocNode DocNode::Map(Location location) {
  DocNode n;
  n.kind = Kind::kMap;
  n.location = std::move(location);
  return n;
}

DocNode DocNode::Sequence(Location location) {
  DocNode n;
  n.kind = Kind::kSequence;
  n.location = std::move(location);
  return n;
}

DocNode DocNode::Scalar(std::string text, bool quoted, Location location) {
  DocNode n;
  n.kind = Kind::kScalar;
  n.scalar = std::move(text);
  n.quoted = quoted;
  n.location = std::move(location);
  return n;
}

std::string describe_node(const DocNode& node) {
  switch (node.kind) {
    case DocNode::Kind::kNull:
      return "nothing";
    case DocNode::Kind::kScalar:
      return "\"" + node.scalar + "\"";
    case DocNode::Kind::kSequence:
      return "a list";
    case DocNode::Kind::kMap:
      return "a map";
  }
  return "?";
}

DocNode parse_document(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    Problem p;
    p.where = at_mark(e.mark, file);
    p.message = "YAML syntax error: " + e.msg;
    throw ConfigError({p});
  }
  Location start;
  start.file = file;
  start.line = 1;
  start.column = 1;
  return convert(root, file, start, nullptr);
}

DocNode parse_override_value(const std::string& text, const Location& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    Problem p;
    p.where = origin;
    p.message = "the value is not valid YAML: " + e.msg;
    throw ConfigError({p});
  }
  // `--set a=` gives an empty string rather than null.
  if (root.IsNull() && text.empty()) {
    return DocNode::Scalar("", true, origin);
  }
  return convert(root, origin.file, origin, &origin);
}

void relocate(DocNode* node, const Location& location) {
  node->location = location;
  for (auto& item : node->items) {
    relocate(&item, location);
  }
  for (auto& e : node->entries) {
    e.key_location = location;
    relocate(&e.value, location);
  }
}

bool same_content(const DocNode& a, const DocNode& b) {
  // Quoting matters only where it changes the meaning ("1" against 1).
  const auto is_string = [](const DocNode& n) {
    return n.quoted || plain_reads_as_string(n.scalar);
  };
  if (a.kind != b.kind || a.scalar != b.scalar || (a.is_scalar() && is_string(a) != is_string(b)) ||
      a.items.size() != b.items.size() || a.entries.size() != b.entries.size()) {
    return false;
  }
  for (size_t i = 0; i < a.items.size(); ++i) {
    if (!same_content(a.items[i], b.items[i])) {
      return false;
    }
  }
  for (size_t i = 0; i < a.entries.size(); ++i) {
    if (a.entries[i].key != b.entries[i].key ||
        !same_content(a.entries[i].value, b.entries[i].value)) {
      return false;
    }
  }
  return true;
}

}  // namespace avm::config
