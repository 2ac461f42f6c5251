// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/dataset/dataset_manifest.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "avm/sdk/status.h"

namespace avm::dataset_source {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw sdk::invalid_argument(path + ": missing or unreadable (is this a dataset folder?)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string at(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) {
    return file;
  }
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

YAML::Node parse(const std::string& file, const std::string& text) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) {
      throw sdk::invalid_argument(file + ": expected a mapping of keys at the top level");
    }
    return root;
  } catch (const YAML::Exception& e) {
    throw sdk::invalid_argument(file + ":" + std::to_string(e.mark.line + 1) + ":" +
                                std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

// `parent[key]`, which must exist; `path` names the parent in messages ("" at the top).
YAML::Node required(const std::string& file, const YAML::Node& parent, const std::string& key,
                    const std::string& path = "") {
  const YAML::Node node = parent[key];
  if (!node) {
    throw sdk::invalid_argument((path.empty() ? file : at(file, parent) + ": " + path) +
                                ": missing key '" + key + "'");
  }
  return node;
}

template <typename T>
T scalar(const std::string& file, const YAML::Node& node, const std::string& key,
         const char* expected) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw sdk::invalid_argument(at(file, node) + ": " + key + ": expected " + expected);
  }
}

std::vector<std::string> string_list(const std::string& file, const YAML::Node& node,
                                     const std::string& key) {
  if (!node.IsSequence()) {
    throw sdk::invalid_argument(at(file, node) + ": " + key + ": expected a list");
  }
  std::vector<std::string> out;
  for (const auto& item : node) {
    out.push_back(scalar<std::string>(file, item, key, "a string"));
  }
  return out;
}

std::string bracketed(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) {
    out += (out.empty() ? "" : ", ") + i;
  }
  return "[" + out + "]";
}

int sensor_index(const std::string& name) {
  for (size_t i = 0; i < kSensorNames.size(); ++i) {
    if (name == kSensorNames[i]) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

void read_rig(const std::string& dir, DatasetManifest* m) {
  const std::string file = dir + "/rig.yaml";
  m->rig_yaml = read_text(file);
  const YAML::Node rig = parse(file, m->rig_yaml);
  const YAML::Node cameras = required(file, rig, "cameras");
  const YAML::Node bev = required(file, rig, "bev");
  if (m->sensors[0]) {
    required(file, rig, "imu");
  }
  if (m->sensors[1]) {
    required(file, rig, "wheels");
  }
  if (!cameras.IsSequence()) {
    throw sdk::invalid_argument(at(file, cameras) + ": cameras: expected a list");
  }
  for (size_t i = 0; i < cameras.size(); ++i) {
    const std::string path = "cameras[" + std::to_string(i) + "]";
    RigCamera c;
    c.name = scalar<std::string>(file, required(file, cameras[i], "name", path), path + ".name",
                                 "a string");
    c.width =
        scalar<int>(file, required(file, cameras[i], "width", path), path + ".width", "an integer");
    c.height = scalar<int>(file, required(file, cameras[i], "height", path), path + ".height",
                           "an integer");
    m->rig_cameras.push_back(c);
  }
  m->bev_width =
      scalar<int>(file, required(file, bev, "width_px", "bev"), "bev.width_px", "an integer");
  m->bev_height =
      scalar<int>(file, required(file, bev, "height_px", "bev"), "bev.height_px", "an integer");
}

}  // namespace

DatasetManifest read_manifest(const std::string& dir) {
  const std::string file = dir + "/dataset.yaml";
  const YAML::Node root = parse(file, read_text(file));
  DatasetManifest m;
  const std::string format =
      scalar<std::string>(file, required(file, root, "format"), "format", "a string");
  if (format != "avm-slam-dataset") {
    throw sdk::invalid_argument(file + ": not an avm-slam dataset (format is '" + format +
                                "', expected 'avm-slam-dataset')");
  }
  const int version =
      scalar<int>(file, required(file, root, "format_version"), "format_version", "an integer");
  if (version > kFormatVersion || version < 1) {
    throw sdk::invalid_argument(
        file + ": format_version " + std::to_string(version) +
        (version > kFormatVersion ? " is newer than this reader (" : " is not supported (") +
        std::to_string(kFormatVersion) + ")");
  }
  if (root["name"]) {
    m.name = scalar<std::string>(file, root["name"], "name", "a string");
  }
  m.cameras = string_list(file, required(file, root, "cameras"), "cameras");
  for (const auto& s : string_list(file, required(file, root, "sensors"), "sensors")) {
    const int i = sensor_index(s);
    if (i < 0) {
      throw sdk::invalid_argument(
          at(file, root["sensors"]) + ": sensors: unknown sensor '" + s +
          "' (known: " + bracketed({kSensorNames.begin(), kSensorNames.end()}) + ")");
    }
    m.sensors[i] = true;
  }
  if (const YAML::Node counts = root["counts"]) {
    for (size_t i = 0; i < kSensorNames.size(); ++i) {
      if (counts[kSensorNames[i]]) {
        m.counts[i] = scalar<int64_t>(file, counts[kSensorNames[i]],
                                      std::string("counts.") + kSensorNames[i], "an integer");
      }
    }
  }
  if (root["start_ns"]) {
    m.start_ns = scalar<int64_t>(file, root["start_ns"], "start_ns", "an integer");
  }
  if (root["end_ns"]) {
    m.end_ns = scalar<int64_t>(file, root["end_ns"], "end_ns", "an integer");
  }
  if (root["truth_files"]) {
    m.truth_files = string_list(file, root["truth_files"], "truth_files");
  }
  read_rig(dir, &m);
  std::vector<std::string> rig_names;
  for (const auto& c : m.rig_cameras) {
    rig_names.push_back(c.name);
  }
  if (rig_names != m.cameras) {
    throw sdk::invalid_argument(file + ": cameras " + bracketed(m.cameras) +
                                " differ from rig.yaml's " + bracketed(rig_names));
  }
  return m;
}

}  // namespace avm::dataset_source
