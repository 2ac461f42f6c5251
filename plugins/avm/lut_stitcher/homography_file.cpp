// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/avm/lut_stitcher/homography_file.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

namespace avm::stitch {
namespace {

class Problems {
 public:
  explicit Problems(std::string path) : path_(std::move(path)) {}
  void add(const YAML::Node& node, const std::string& key, const std::string& what) {
    const YAML::Mark mark = node.Mark();
    std::string where = path_;
    if (mark.line >= 0) {
      where += ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
    }
    list_.push_back(where + ": " + key + ": " + what);
  }
  void add(const std::string& what) { list_.push_back(path_ + ": " + what); }
  void throw_if_any() const {
    if (list_.empty()) {
      return;
    }
    std::string text = "homography file: ";
    for (size_t i = 0; i < list_.size(); ++i) {
      text += (i ? "; " : "") + list_[i];
    }
    throw std::invalid_argument(text);
  }

 private:
  std::string path_;
  std::vector<std::string> list_;
};

bool read_number(const YAML::Node& node, double* out) {
  if (!node.IsScalar()) {
    return false;
  }
  try {
    *out = node.as<double>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

// A 3x3 matrix as nested rows or nine numbers.
bool read_matrix(const YAML::Node& node, Eigen::Matrix3d* m) {
  if (!node.IsSequence()) {
    return false;
  }
  if (node.size() == 9) {
    for (int i = 0; i < 9; ++i) {
      if (!read_number(node[i], &(*m)(i / 3, i % 3))) {
        return false;
      }
    }
    return true;
  }
  if (node.size() != 3) {
    return false;
  }
  for (int r = 0; r < 3; ++r) {
    if (!node[r].IsSequence() || node[r].size() != 3) {
      return false;
    }
    for (int c = 0; c < 3; ++c) {
      if (!read_number(node[r][c], &(*m)(r, c))) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

std::vector<UndistortedHomography> read_homography_file(
    const std::string& path, const std::vector<std::string>& camera_names) {
  Problems problems(path);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument("homography file: " + path + ": cannot be read");
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("homography file: " + path + ":" + std::to_string(e.mark.line + 1) +
                                ":" + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) {
    problems.add("expected a map with homography_version and cameras");
    problems.throw_if_any();
  }
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>();
    if (key != "homography_version" && key != "cameras") {
      problems.add(item.first, key, "unknown key (known: homography_version, cameras)");
    }
  }
  double version = 0.0;
  if (!root["homography_version"] || !read_number(root["homography_version"], &version) ||
      version != 1.0) {
    problems.add(root, "homography_version", "required, must be 1");
  }
  const YAML::Node cameras = root["cameras"];
  std::vector<UndistortedHomography> out(camera_names.size());
  if (!cameras || !cameras.IsMap()) {
    problems.add(root, "cameras", "required: a map from camera name to H, K_u, size");
    problems.throw_if_any();
  }
  const std::set<std::string> known(camera_names.begin(), camera_names.end());
  for (const auto& item : cameras) {
    const std::string name = item.first.as<std::string>();
    if (known.count(name) == 0) {
      problems.add(item.first, "cameras." + name, "not a camera of the rig");
    }
  }
  for (size_t i = 0; i < camera_names.size(); ++i) {
    const std::string key = "cameras." + camera_names[i];
    const YAML::Node cam = cameras[camera_names[i]];
    if (!cam || !cam.IsMap()) {
      problems.add(cameras, key, "missing (every rig camera needs H, K_u, size)");
      continue;
    }
    for (const auto& entry : cam) {
      const std::string k = entry.first.as<std::string>();
      if (k != "H" && k != "K_u" && k != "size") {
        problems.add(entry.first, key + ("." + k), "unknown key (known: H, K_u, size)");
      }
    }
    if (!cam["H"] || !read_matrix(cam["H"], &out[i].H_bev_undistorted)) {
      problems.add(cam["H"] ? cam["H"] : cam, key + ".H", "expected a 3x3 matrix of numbers");
    }
    if (!cam["K_u"] || !read_matrix(cam["K_u"], &out[i].K_undistorted)) {
      problems.add(cam["K_u"] ? cam["K_u"] : cam, key + ".K_u", "expected a 3x3 matrix of numbers");
    }
    const YAML::Node size = cam["size"];
    double w = 0.0, h = 0.0;
    if (!size || !size.IsSequence() || size.size() != 2 || !read_number(size[0], &w) ||
        !read_number(size[1], &h) || w < 1 || h < 1 || w != static_cast<int>(w) ||
        h != static_cast<int>(h)) {
      problems.add(size ? size : cam, key + ".size", "expected [width, height], positive integers");
    } else {
      out[i].width = static_cast<int>(w);
      out[i].height = static_cast<int>(h);
    }
  }
  problems.throw_if_any();
  return out;
}

std::string homography_file_text(const std::vector<std::string>& camera_names,
                                 const std::vector<UndistortedHomography>& homographies) {
  std::ostringstream out;
  out.precision(17);
  out << "homography_version: 1\ncameras:\n";
  const auto matrix = [&out](const Eigen::Matrix3d& m) {
    out << "[";
    for (int r = 0; r < 3; ++r) {
      out << (r ? ", [" : "[") << m(r, 0) << ", " << m(r, 1) << ", " << m(r, 2) << "]";
    }
    out << "]\n";
  };
  for (size_t i = 0; i < camera_names.size() && i < homographies.size(); ++i) {
    out << "  " << camera_names[i] << ":\n    H: ";
    matrix(homographies[i].H_bev_undistorted);
    out << "    K_u: ";
    matrix(homographies[i].K_undistorted);
    out << "    size: [" << homographies[i].width << ", " << homographies[i].height << "]\n";
  }
  return out.str();
}

}  // namespace avm::stitch
