// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/rig/calibration_import.h"

#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/core/persistence.hpp>

namespace avm::rig {
namespace {

std::string join_lines(const std::vector<std::string>& problems) {
  std::string out;
  for (const auto& p : problems) out += (out.empty() ? "" : "\n") + p;
  return out;
}

// Collects problems while reading one file's keys.
class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path) {
    if (!std::filesystem::exists(path)) {
      fail("", "cannot read: no such file");
      return;
    }
    try {
      storage_.open(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML);
    } catch (const cv::Exception& e) {
      fail("", std::string("not OpenCV FileStorage YAML: ") + e.err);
      return;
    }
    if (!storage_.isOpened()) fail("", "not OpenCV FileStorage YAML");
  }

  bool ok() const { return storage_.isOpened(); }
  cv::FileNode root() const { return storage_.root(); }

  // A finite number at `node`, named `key` in messages.
  double number(const cv::FileNode& node, const std::string& key) {
    if (node.empty() || node.isNone()) {
      fail(key, "missing");
      return 0.0;
    }
    if (!node.isReal() && !node.isInt()) {
      fail(key, "expected a number");
      return 0.0;
    }
    const double v = static_cast<double>(node);
    if (!std::isfinite(v)) fail(key, "not finite");
    return v;
  }
  double number(const std::string& key) { return number(storage_[key], key); }
  double number_in(const std::string& section, const std::string& key) {
    const cv::FileNode s = storage_[section];
    if (s.empty() || !s.isMap()) {
      fail(section + "." + key, "missing (no map '" + section + "')");
      return 0.0;
    }
    return number(s[key], section + "." + key);
  }
  // A matrix (!!opencv-matrix) or a sequence of numbers with `count` elements.
  std::vector<double> values(const std::string& key, size_t count, bool required = true) {
    const cv::FileNode node = storage_[key];
    if (node.empty() || node.isNone()) {
      if (required) fail(key, "missing");
      return {};
    }
    std::vector<double> out;
    if (node.isSeq()) {
      for (const auto& item : node) out.push_back(number(item, key));
    } else {
      cv::Mat m;
      try {
        node >> m;
      } catch (const cv::Exception&) {
      }
      if (m.empty()) {
        fail(key, "expected a matrix or a list of numbers");
        return {};
      }
      m.convertTo(m, CV_64F);
      out.assign(m.begin<double>(), m.end<double>());
    }
    if (out.size() != count) {
      fail(key, "expected " + std::to_string(count) + " values, got " + std::to_string(out.size()));
      return {};
    }
    return out;
  }
  std::string text(const std::string& key) {
    const cv::FileNode node = storage_[key];
    if (!node.isString()) {
      fail(key, "missing or not a string");
      return "";
    }
    return static_cast<std::string>(node);
  }
  bool has(const std::string& key) const {
    const cv::FileNode node = storage_[key];
    return !node.empty() && !node.isNone();
  }
  void fail(const std::string& key, const std::string& problem) {
    problems_.push_back(path_ + ": " + (key.empty() ? "" : key + ": ") + problem);
  }
  void finish() const {
    if (!problems_.empty()) throw CalibrationImportError(problems_);
  }

 private:
  std::string path_;
  cv::FileStorage storage_;
  std::vector<std::string> problems_;
};

void set(ImportedCamera* camera, const std::string& name, double value) {
  camera->params.set(name, sdk::ParamValue::Double(value));
}

void read_size(Reader& r, ImportedCamera* camera) {
  if (r.has("resolution")) {
    const auto size = r.values("resolution", 2);
    if (size.size() == 2) {
      camera->width = static_cast<int>(size[0]);
      camera->height = static_cast<int>(size[1]);
    }
  } else {
    camera->width = static_cast<int>(r.number("image_width"));
    camera->height = static_cast<int>(r.number("image_height"));
  }
  if (camera->width <= 0 || camera->height <= 0) {
    r.fail("image size", "must be positive, got " + std::to_string(camera->width) + "x" +
                             std::to_string(camera->height));
  }
}

}  // namespace

CalibrationImportError::CalibrationImportError(std::vector<std::string> problems)
    : std::runtime_error(join_lines(problems)), problems_(std::move(problems)) {}

ImportedCamera import_opencv_fisheye(const std::string& path) {
  Reader r(path);
  r.finish();
  ImportedCamera camera;
  camera.model = "kannala_brandt";
  read_size(r, &camera);
  const auto K = r.values("camera_matrix", 9);
  const auto D = r.values("dist_coeffs", 4);
  if (K.size() == 9 && (K[1] != 0.0 || K[3] != 0.0 || K[6] != 0.0 || K[7] != 0.0 || K[8] != 1.0)) {
    r.fail("camera_matrix", "expected [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] (no skew)");
  }
  std::vector<double> scale = {1.0, 1.0}, shift = {0.0, 0.0};
  if (r.has("scale_xy")) scale = r.values("scale_xy", 2);
  if (r.has("shift_xy")) shift = r.values("shift_xy", 2);
  std::optional<std::vector<double>> H;
  if (r.has("project_matrix")) H = r.values("project_matrix", 9);
  r.finish();

  set(&camera, "fx", K[0]);
  set(&camera, "fy", K[4]);
  set(&camera, "cx", K[2]);
  set(&camera, "cy", K[5]);
  for (int i = 0; i < 4; ++i) set(&camera, "k" + std::to_string(i + 1), D[i]);
  Eigen::Matrix3d K_u;
  K_u << K[0] * scale[0], 0.0, K[2] + shift[0], 0.0, K[4] * scale[1], K[5] + shift[1], 0.0, 0.0,
      1.0;
  camera.K_undistorted = K_u;
  if (H) {
    camera.H_bev_undistorted =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(H->data());
  }
  return camera;
}

ImportedCamera import_camodocal(const std::string& path) {
  Reader r(path);
  r.finish();
  ImportedCamera camera;
  read_size(r, &camera);
  const std::string type = r.text("model_type");
  if (type == "MEI") {
    camera.model = "mei";
    set(&camera, "xi", r.number_in("mirror_parameters", "xi"));
    for (const char* k : {"k1", "k2", "p1", "p2"}) {
      set(&camera, k, r.number_in("distortion_parameters", k));
    }
    for (const char* k : {"gamma1", "gamma2", "u0", "v0"}) {
      set(&camera, k, r.number_in("projection_parameters", k));
    }
  } else if (type == "KANNALA_BRANDT") {
    camera.model = "kannala_brandt";
    // CamOdoCal's k2..k5 are cv::fisheye's k1..k4.
    const char* const camodocal[] = {"k2", "k3", "k4", "k5"};
    for (int i = 0; i < 4; ++i) {
      set(&camera, "k" + std::to_string(i + 1), r.number_in("projection_parameters", camodocal[i]));
    }
    set(&camera, "fx", r.number_in("projection_parameters", "mu"));
    set(&camera, "fy", r.number_in("projection_parameters", "mv"));
    set(&camera, "cx", r.number_in("projection_parameters", "u0"));
    set(&camera, "cy", r.number_in("projection_parameters", "v0"));
  } else if (type == "PINHOLE") {
    camera.model = "pinhole";
    for (const char* k : {"k1", "k2", "p1", "p2"}) {
      set(&camera, k, r.number_in("distortion_parameters", k));
    }
    for (const char* k : {"fx", "fy", "cx", "cy"}) {
      set(&camera, k, r.number_in("projection_parameters", k));
    }
  } else if (!type.empty()) {
    r.fail("model_type", "\"" + type + "\" is not one of MEI, KANNALA_BRANDT, PINHOLE");
  }
  r.finish();
  return camera;
}

Eigen::Isometry3d T_base_cam_from_vehicle(const Eigen::Isometry3d& T_base_vehicle,
                                          const Eigen::Vector3d& translation_vehicle_cam,
                                          const Eigen::Quaterniond& q_vehicle_cam) {
  if (!(std::abs(q_vehicle_cam.norm() - 1.0) <= 1e-6)) {
    throw std::invalid_argument("extrinsic quaternion is not unit (norm " +
                                std::to_string(q_vehicle_cam.norm()) + ")");
  }
  Eigen::Isometry3d T_vehicle_cam = Eigen::Isometry3d::Identity();
  T_vehicle_cam.linear() = q_vehicle_cam.normalized().toRotationMatrix();
  T_vehicle_cam.translation() = translation_vehicle_cam;
  return T_base_vehicle * T_vehicle_cam;
}

}  // namespace avm::rig
