// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/validator.h"

#include <algorithm>
#include <map>
#include <optional>
#include <utility>

#include "avm/sdk/family.h"
#include "framework/config/nearest_name.h"
#include "framework/config/param_conversion.h"
#include "framework/config/source_file.h"

namespace avm::config {
namespace {

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

bool is_simple_name(const std::string& s) {
  if (s.empty()) {
    return false;
  }
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) {
      return false;
    }
  }
  return true;
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

std::string suggestion(const std::string& given, const std::vector<std::string>& known,
                       const std::string& list_label) {
  const std::string near = nearest_name(given, known);
  if (!near.empty()) {
    return "; did you mean " + quoted(near) + "?";
  }
  return "; " + list_label + ": " + join_names(known);
}

// The plugin a slot's name field chose, for its sibling params field.
struct PluginChoice {
  std::string name;
  const std::vector<sdk::ParamSpec>* specs = nullptr;  // null: not checked (types inferred)
  bool rejected = false;                               // unknown, already reported
  avm_family family{};
};
using Choices = std::map<std::string, PluginChoice>;

class Validator {
 public:
  Validator(const ValidationContext& context, ValidationResult* result)
      : context_(context), result_(result) {}

  std::optional<DocNode> section(const DocNode& node, const Field& schema,
                                 const std::string& path) {
    if (!node.is_map() && !node.is_null()) {
      problem(node.location, path, "expected a map, got " + describe_node(node));
      return std::nullopt;
    }
    check_duplicates(node, path);
    for (const auto& e : node.entries) {
      if (schema.child(e.key) == nullptr) {
        problem(e.key_location, child_path(path, e.key),
                "unknown key " + quoted(e.key) +
                    suggestion(e.key, schema.child_names(), "expected one of"));
      }
    }
    DocNode out = DocNode::Map(node.location);
    Choices choices;
    for (const auto& f : schema.fields) {
      const std::string key_path = child_path(path, f.name);
      const DocEntry* given = nullptr;
      for (const auto& e : node.entries) {
        if (e.key == f.name) {
          given = &e;
          break;
        }
      }
      std::optional<DocNode> value;
      Location key_location;
      if (given != nullptr) {
        key_location = given->key_location;
        value = field(given->value, f, key_path, &choices);
      } else if (f.presence == Presence::kRequired) {
        problem(node.location, key_path, "missing; expected " + expectation(f));
      } else if (f.presence == Presence::kDefault) {
        value = default_of(f, key_path, node.location, &choices);
        if (value) {
          value->defaulted = true;
        }
      }
      if (value) {
        out.entries.push_back(DocEntry{f.name, key_location, std::move(*value)});
      }
    }
    return out;  // without the keys that failed, for further checks
  }

  void problem(const Location& where, const std::string& path, std::string message) {
    result_->problems.push_back(Problem{where, path, std::move(message)});
  }

 private:
  static std::string expectation(const Field& f) {
    switch (f.kind) {
      case FieldKind::kValue:
        return f.spec.expectation();
      case FieldKind::kSection:
      case FieldKind::kFreeMap:
      case FieldKind::kPluginParams:
        return "a map";
      case FieldKind::kRecords:
        return "a list of maps";
      case FieldKind::kPluginName:
        return std::string("a ") + sdk::family_name(f.family) + " plugin name";
    }
    return "?";
  }

  std::optional<DocNode> field(const DocNode& node, const Field& f, const std::string& path,
                               Choices* choices) {
    switch (f.kind) {
      case FieldKind::kValue:
        return value(node, f, path);
      case FieldKind::kSection:
        return section(node, f, path);
      case FieldKind::kRecords:
        return records(node, f, path);
      case FieldKind::kPluginName:
        return plugin_name(node, f, path, choices);
      case FieldKind::kPluginParams:
        return plugin_params(node, f, path, *choices);
      case FieldKind::kFreeMap:
        return free_map(node, path);
    }
    return std::nullopt;
  }

  std::optional<DocNode> default_of(const Field& f, const std::string& path, const Location& parent,
                                    Choices* choices) {
    switch (f.kind) {
      case FieldKind::kValue:
        return leaf(DocNode(), resolved(f.spec.default_value, f), true);
      case FieldKind::kSection:
      case FieldKind::kPluginParams:
      case FieldKind::kFreeMap: {
        DocNode empty;
        empty.location = parent;
        return field(empty, f, path, choices);
      }
      case FieldKind::kRecords: {
        DocNode list = f.default_yaml.empty() ? DocNode::Sequence(parent)
                                              : parse_document(f.default_yaml, "<default>");
        return records(list, f, path);
      }
      case FieldKind::kPluginName:
        (*choices)[f.name] = PluginChoice{"", nullptr, false, f.family};
        return leaf(DocNode(), sdk::ParamValue::String(""), true);
    }
    return std::nullopt;
  }

  static DocNode leaf(const DocNode& from, sdk::ParamValue v, bool by_spec) {
    DocNode n;
    n.kind = from.is_null() ? DocNode::Kind::kScalar : from.kind;
    n.location = from.location;
    n.value = std::move(v);
    n.typed_by_spec = by_spec;
    return n;
  }

  std::string resolve(const std::string& p, PathBase base) const {
    return resolve_path(p, base == PathBase::kFile ? context_.base_dir : context_.working_dir);
  }

  // A plugin's file parameter naming a built-in file: a real copy of it (source_file.h).
  static sdk::ParamValue plugin_readable(sdk::ParamValue v) {
    if (v.type() == AVM_PARAM_PATH) {
      return sdk::ParamValue::Path(plugin_readable_path(v.as_string()));
    }
    return v;
  }

  sdk::ParamValue resolved(const sdk::ParamValue& v, const Field& f) const {
    if (v.type() == AVM_PARAM_PATH) {
      return sdk::ParamValue::Path(resolve(v.as_string(), f.path_base));
    }
    if (v.type() == AVM_PARAM_STRING_LIST && f.items_are_paths) {
      std::vector<std::string> list;
      for (const auto& p : v.as_string_list()) {
        list.push_back(resolve(p, f.path_base));
      }
      return sdk::ParamValue::StringList(std::move(list));
    }
    return v;
  }

  std::optional<DocNode> value(const DocNode& node, const Field& f, const std::string& path) {
    auto v = convert_value(f.spec, node, path, &result_->problems);
    if (!v) {
      return std::nullopt;
    }
    return leaf(node, resolved(*v, f), true);
  }

  std::optional<DocNode> records(const DocNode& node, const Field& f, const std::string& path) {
    if (!node.is_sequence() && !node.is_null()) {
      problem(node.location, path, "expected a list of maps, got " + describe_node(node));
      return std::nullopt;
    }
    DocNode out = DocNode::Sequence(node.location);
    std::vector<size_t> index_of;  // out.items[k] is node.items[index_of[k]]
    for (size_t i = 0; i < node.items.size(); ++i) {
      const DocNode& item = node.items[i];
      const std::string item_path = record_path(path, item, i, f.record_key);
      if (!item.is_map()) {
        problem(item.location, item_path, "expected a map, got " + describe_node(item));
        continue;
      }
      if (auto checked = section(item, f, item_path)) {
        out.items.push_back(std::move(*checked));
        index_of.push_back(i);
      }
    }
    if (node.items.size() < f.min_items) {
      problem(node.location, path,
              "expected at least " + std::to_string(f.min_items) + " item" +
                  (f.min_items == 1 ? "" : "s") + ", got " + std::to_string(node.items.size()));
    }
    for (const auto& unique : f.unique_fields) {
      for (size_t i = 0; i < out.items.size(); ++i) {
        const DocNode* a = out.items[i].find(unique);
        for (size_t j = 0; a != nullptr && a->value && j < i; ++j) {
          const DocNode* b = out.items[j].find(unique);
          if (b == nullptr || !b->value || !same_value(*a->value, *b->value)) {
            continue;
          }
          problem(a->location,
                  record_path(path, out.items[i], index_of[i], f.record_key) + "." + unique,
                  "duplicate " + unique + " " + a->value->to_string() + " (also given at " +
                      b->location.to_string() + ")");
          break;
        }
      }
    }
    return out;
  }

  std::optional<DocNode> plugin_name(const DocNode& node, const Field& f, const std::string& path,
                                     Choices* choices) {
    PluginChoice choice;
    choice.family = f.family;
    const std::string family = sdk::family_name(f.family);
    if (!node.is_scalar() && !node.is_null()) {
      problem(node.location, path,
              "expected a " + family + " plugin name, got " + describe_node(node));
      choice.rejected = true;
      (*choices)[f.name] = choice;
      return std::nullopt;
    }
    choice.name = node.is_null() ? "" : node.scalar;
    if (choice.name.empty() && !f.plugin_optional) {
      problem(node.location, path, "expected a " + family + " plugin name, got \"\"");
      choice.rejected = true;
    } else if (!choice.name.empty() && context_.schemas != nullptr) {
      choice.specs = context_.schemas->find(f.family, choice.name);
      if (choice.specs == nullptr) {
        const std::vector<std::string> names = context_.schemas->names(f.family);
        const std::string near = nearest_name(choice.name, names);
        std::string message = "unknown " + family + " plugin " + quoted(choice.name) + ";" +
                              (near.empty() ? "" : " did you mean " + quoted(near) + "?") +
                              " available: " + join_names(names);
        const bool lenient =
            std::find(context_.lenient_families.begin(), context_.lenient_families.end(),
                      f.family) != context_.lenient_families.end();
        if (lenient) {
          result_->warnings.push_back(
              Problem{node.location, path, message + "; its parameters are not checked"});
        } else {
          problem(node.location, path, message);
          choice.rejected = true;
        }
      }
    }
    (*choices)[f.name] = choice;
    if (choice.rejected) {
      return std::nullopt;
    }
    return leaf(node, sdk::ParamValue::String(choice.name), true);
  }

  std::optional<DocNode> plugin_params(const DocNode& node, const Field& f, const std::string& path,
                                       const Choices& choices) {
    const auto it = choices.find(f.plugin_field);
    const PluginChoice choice = it != choices.end() ? it->second : PluginChoice{};
    if (!node.is_map() && !node.is_null()) {
      problem(node.location, path, "expected a map of parameters, got " + describe_node(node));
      return std::nullopt;
    }
    check_duplicates(node, path);
    DocNode out = DocNode::Map(node.location);
    if (choice.rejected) {
      return out;  // the plugin name's problem says it all
    }
    if (choice.name.empty()) {
      if (!node.entries.empty()) {
        problem(node.location, path,
                "parameters given but no plugin is selected (" + f.plugin_field + " is \"\")");
        return std::nullopt;
      }
      return out;
    }
    if (choice.specs == nullptr) {
      for (const auto& e : node.entries) {
        auto v = infer_value(e.value, child_path(path, e.key), &result_->problems);
        if (v) {
          out.entries.push_back(
              DocEntry{e.key, e.key_location, leaf(e.value, std::move(*v), false)});
        }
      }
      return out;
    }
    std::vector<std::string> known;
    for (const auto& s : *choice.specs) {
      known.push_back(s.name);
    }
    for (const auto& e : node.entries) {
      if (std::find(known.begin(), known.end(), e.key) == known.end()) {
        problem(e.key_location, child_path(path, e.key),
                "unknown parameter " + quoted(e.key) + " of " + sdk::family_name(choice.family) +
                    " plugin " + quoted(choice.name) + suggestion(e.key, known, "known"));
      }
    }
    Field as_field;
    as_field.path_base = PathBase::kFile;  // DESIGN §3: plugin paths are relative to the file
    for (const auto& spec : *choice.specs) {
      const DocEntry* given = nullptr;
      for (const auto& e : node.entries) {
        if (e.key == spec.name) {
          given = &e;
          break;
        }
      }
      if (given == nullptr) {
        DocNode d = leaf(DocNode(), plugin_readable(resolved(spec.default_value, as_field)), true);
        d.defaulted = true;
        out.entries.push_back(DocEntry{spec.name, Location{}, std::move(d)});
        continue;
      }
      auto v = convert_value(spec, given->value, child_path(path, spec.name), &result_->problems);
      if (!v) {
        continue;
      }
      out.entries.push_back(
          DocEntry{spec.name, given->key_location,
                   leaf(given->value, plugin_readable(resolved(*v, as_field)), true)});
    }
    return out;
  }

  std::optional<DocNode> free_map(const DocNode& node, const std::string& path) {
    if (!node.is_map() && !node.is_null()) {
      problem(node.location, path, "expected a map, got " + describe_node(node));
      return std::nullopt;
    }
    check_duplicates(node, path);
    DocNode out = node;
    out.kind = DocNode::Kind::kMap;
    return out;
  }

  void check_duplicates(const DocNode& map, const std::string& path) {
    for (size_t i = 0; i < map.entries.size(); ++i) {
      for (size_t j = 0; j < i; ++j) {
        if (map.entries[i].key != map.entries[j].key) {
          continue;
        }
        problem(map.entries[i].key_location, child_path(path, map.entries[i].key),
                "given twice (first at " + map.entries[j].key_location.to_string() + ")");
        break;
      }
    }
  }

  const ValidationContext& context_;
  ValidationResult* result_;
};

}  // namespace

std::string record_path(const std::string& list_path, const DocNode& item, size_t index,
                        const std::string& record_key) {
  const DocNode* key = item.is_map() && !record_key.empty() ? item.find(record_key) : nullptr;
  if (key != nullptr && key->is_scalar() && is_simple_name(key->scalar)) {
    return list_path + "." + key->scalar;
  }
  if (key != nullptr && key->value && key->value->type() == AVM_PARAM_STRING &&
      is_simple_name(key->value->as_string())) {
    return list_path + "." + key->value->as_string();
  }
  return list_path + "[" + std::to_string(index) + "]";
}

ValidationResult validate_document(const DocNode& root, const Field& schema,
                                   const ValidationContext& context) {
  ValidationResult result;
  Validator validator(context, &result);
  if (!root.is_map() && !root.is_null()) {
    validator.problem(root.location, "", "expected a map of keys, got " + describe_node(root));
  } else if (auto effective = validator.section(root, schema, "")) {
    result.effective = std::move(*effective);
  }
  sort_problems(&result.problems);
  sort_problems(&result.warnings);
  return result;
}

}  // namespace avm::config
