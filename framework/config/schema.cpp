// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/schema.h"

#include <utility>

#include "avm/sdk/family.h"

namespace avm::config {
namespace {

void collect_paths(const Field& field, const std::string& prefix, std::vector<std::string>* out,
                   std::vector<const Field*>* fields) {
  for (const auto& f : field.fields) {
    const std::string path = prefix.empty() ? f.name : prefix + "." + f.name;
    out->push_back(f.kind == FieldKind::kRecords ? path + "[]" : path);
    if (fields != nullptr) {
      fields->push_back(&f);
    }
    if (f.kind == FieldKind::kSection) {
      collect_paths(f, path, out, fields);
    }
    if (f.kind == FieldKind::kRecords) {
      collect_paths(f, path + "[]", out, fields);
    }
  }
}

std::string describe_field(const Field& f) {
  std::string text;
  switch (f.kind) {
    case FieldKind::kValue:
      text = f.spec.expectation();
      if (f.presence == Presence::kDefault) {
        text += ", default " + f.spec.default_value.to_string();
      }
      if (f.items_are_paths || f.spec.type() == AVM_PARAM_PATH) {
        text += f.path_base == PathBase::kFile ? ", relative to the file"
                                               : ", relative to the working folder";
      }
      break;
    case FieldKind::kSection:
      text = "map";
      break;
    case FieldKind::kRecords:
      text = "list of maps";
      break;
    case FieldKind::kPluginName:
      text = std::string(sdk::family_name(f.family)) + " plugin name" +
             (f.plugin_optional ? " (\"\" = off)" : "");
      break;
    case FieldKind::kPluginParams:
      text = "parameters of the plugin named by " + f.plugin_field;
      break;
    case FieldKind::kFreeMap:
      text = "map of any keys";
      break;
  }
  if (f.presence == Presence::kRequired) {
    text += ", required";
  }
  if (f.presence == Presence::kOptional) {
    text += ", optional";
  }
  return text + ": " + f.doc;
}

}  // namespace

const Field* Field::child(const std::string& child_name) const {
  for (const auto& f : fields) {
    if (f.name == child_name) {
      return &f;
    }
  }
  return nullptr;
}

std::vector<std::string> Field::child_names() const {
  std::vector<std::string> names;
  for (const auto& f : fields) {
    names.push_back(f.name);
  }
  return names;
}

Field value_field(sdk::ParamSpec spec, Presence presence) {
  Field f;
  f.kind = FieldKind::kValue;
  f.name = spec.name;
  f.doc = spec.doc;
  f.presence = presence;
  f.spec = std::move(spec);
  return f;
}

Field path_list_field(std::string name, std::string doc, PathBase base) {
  Field f = value_field(sdk::ParamSpec::StringList(std::move(name), {}, std::move(doc)));
  f.items_are_paths = true;
  f.path_base = base;
  return f;
}

Field section_field(std::string name, std::string doc, std::vector<Field> fields,
                    Presence presence) {
  Field f;
  f.kind = FieldKind::kSection;
  f.name = std::move(name);
  f.doc = std::move(doc);
  f.presence = presence;
  f.fields = std::move(fields);
  return f;
}

Field records_field(std::string name, std::string doc, std::vector<Field> fields,
                    std::string record_key, std::vector<std::string> unique_fields,
                    size_t min_items, std::string default_yaml, Presence presence) {
  Field f = section_field(std::move(name), std::move(doc), std::move(fields), presence);
  f.kind = FieldKind::kRecords;
  f.record_key = std::move(record_key);
  f.unique_fields = std::move(unique_fields);
  f.min_items = min_items;
  f.default_yaml = std::move(default_yaml);
  return f;
}

Field plugin_name_field(std::string name, avm_family family, std::string doc, bool optional) {
  Field f;
  f.kind = FieldKind::kPluginName;
  f.name = std::move(name);
  f.doc = std::move(doc);
  f.presence = optional ? Presence::kDefault : Presence::kRequired;
  f.family = family;
  f.plugin_optional = optional;
  return f;
}

Field plugin_params_field(std::string name, std::string plugin_field, std::string doc) {
  Field f;
  f.kind = FieldKind::kPluginParams;
  f.name = std::move(name);
  f.doc = std::move(doc);
  f.plugin_field = std::move(plugin_field);
  return f;
}

Field plugin_slot_field(std::string name, avm_family family, std::string doc) {
  const std::string family_text = sdk::family_name(family);
  return section_field(
      std::move(name), std::move(doc),
      {plugin_name_field("plugin", family, "the " + family_text + " plugin; \"\" = stage off",
                         true),
       plugin_params_field("params", "plugin", "its parameters; absent ones take the default")});
}

Field free_map_field(std::string name, std::string doc) {
  Field f;
  f.kind = FieldKind::kFreeMap;
  f.name = std::move(name);
  f.doc = std::move(doc);
  return f;
}

std::vector<std::string> schema_key_paths(const Field& root) {
  std::vector<std::string> paths;
  collect_paths(root, "", &paths, nullptr);
  return paths;
}

std::string describe_schema(const Field& root) {
  std::vector<std::string> paths;
  std::vector<const Field*> fields;
  collect_paths(root, "", &paths, &fields);
  std::string text;
  for (size_t i = 0; i < paths.size(); ++i) {
    text += paths[i] + ": " + describe_field(*fields[i]) + "\n";
  }
  return text;
}

}  // namespace avm::config
