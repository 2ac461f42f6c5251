// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/rig/rig_loader.h"

#include <utility>

#include "framework/config/document_emitter.h"
#include "framework/config/effective_access.h"
#include "framework/config/source_file.h"
#include "framework/config/validator.h"
#include "framework/rig/rig_pose.h"
#include "framework/rig/rig_schema.h"

namespace avm::rig {
namespace {

using config::DocNode;
using config::Problem;

bool is_frame_name(const std::string& s) {
  if (s.empty()) {
    return false;
  }
  for (char c : s) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) {
      return false;
    }
  }
  return true;
}

const sdk::ParamValue* value_of(const DocNode& map, const std::string& key) {
  const DocNode* n = map.is_map() ? map.find(key) : nullptr;
  return n != nullptr && n->value ? &*n->value : nullptr;
}

// Checks beyond single keys, on what validation could check (keys that failed are absent).
class RigChecks {
 public:
  RigChecks(const config::PluginSchemas* schemas, std::vector<Problem>* problems)
      : schemas_(schemas), problems_(problems) {}

  void run(DocNode* e) {
    if (DocNode* cameras = e->find("cameras")) {
      for (size_t i = 0; i < cameras->items.size(); ++i) {
        camera(&cameras->items[i], config::record_path("cameras", cameras->items[i], i, "name"));
      }
    }
    if (const DocNode* bev = e->find("bev")) {
      check_bev(*bev);
    }
    if (const DocNode* imu = e->find("imu")) {
      if (const DocNode* pose = imu->find("T_base_imu")) {
        check_pose(*pose, "imu.T_base_imu");
      }
    }
    if (const DocNode* pose = e->find("T_base_vehicle")) {
      check_pose(*pose, "T_base_vehicle");
    }
  }

 private:
  void add(const config::Location& where, std::string path, std::string message) {
    problems_->push_back(Problem{where, std::move(path), std::move(message)});
  }

  void camera(DocNode* cam, const std::string& path) {
    const DocNode* name = cam->find("name");
    if (name != nullptr && name->value && !is_frame_name(name->value->as_string())) {
      add(name->location, path + ".name",
          "expected letters, digits and '_' (it names the frame <name>_optical), got \"" +
              name->value->as_string() + "\"");
    }
    if (const DocNode* pose = cam->find("T_base_cam")) {
      check_pose(*pose, path + ".T_base_cam");
    }
    DocNode* params = cam->find("params");
    const sdk::ParamValue* model = value_of(*cam, "model");
    if (params == nullptr || model == nullptr) {
      return;
    }
    const std::vector<sdk::ParamSpec>* specs =
        schemas_ != nullptr ? schemas_->find(AVM_FAMILY_CAMERA_MODEL, model->as_string()) : nullptr;
    for (const char* key : {"width", "height"}) {
      const sdk::ParamValue* size = value_of(*cam, key);
      DocNode* given = params->find(key);
      if (size == nullptr) {
        continue;
      }
      if (given != nullptr && !given->defaulted && given->value) {
        const sdk::ParamValue& v = *given->value;
        const bool same = v.type() == AVM_PARAM_INT64 && v.as_int() == size->as_int();
        if (!same) {
          add(given->location, path + ".params." + key,
              v.to_string() + " differs from the camera's " + key + " " + size->to_string() +
                  "; give the image size once, as the camera's width and height");
        }
        continue;
      }
      // The camera's size is the model's, where the model declares it.
      if (given != nullptr && specs != nullptr) {
        for (const auto& s : *specs) {
          if (s.name == key && s.type() == AVM_PARAM_INT64) {
            given->value = *size;
            given->defaulted = false;
          }
        }
      }
    }
  }

  void check_bev(const DocNode& bev) {
    const DocNode* base = bev.find("base_link_px");
    const sdk::ParamValue* w = value_of(bev, "width_px");
    const sdk::ParamValue* h = value_of(bev, "height_px");
    if (base == nullptr || !base->value || w == nullptr || h == nullptr) {
      return;
    }
    const auto& uv = base->value->as_array();
    const double max_u = static_cast<double>(w->as_int()) - 0.5;
    const double max_v = static_cast<double>(h->as_int()) - 0.5;
    if (uv[0] < -0.5 || uv[0] > max_u || uv[1] < -0.5 || uv[1] > max_v) {
      add(base->location, "bev.base_link_px",
          "expected a pixel inside the " + std::to_string(w->as_int()) + "x" +
              std::to_string(h->as_int()) + " BEV image, got " + base->value->to_string());
    }
  }

  void check_pose(const DocNode& pose, const std::string& path) {
    const DocNode* matrix = pose.find("matrix");
    const bool has_rpy = pose.find("translation") != nullptr || pose.find("rpy_deg") != nullptr;
    if (matrix != nullptr && has_rpy) {
      add(pose.location, path, "expected either {translation, rpy_deg} or {matrix}, not both");
      return;
    }
    if (matrix == nullptr || !matrix->value) {
      return;
    }
    const std::string what = check_rigid_matrix(matrix->value->as_array());
    if (!what.empty()) {
      add(matrix->location, path + ".matrix", "expected a rigid transform: " + what);
    }
  }

  const config::PluginSchemas* schemas_;
  std::vector<Problem>* problems_;
};

Eigen::Isometry3d pose_of(const DocNode& pose) {
  if (const sdk::ParamValue* m = value_of(pose, "matrix")) {
    return pose_from_matrix(m->as_array());
  }
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  if (const sdk::ParamValue* v = value_of(pose, "translation")) {
    t = Eigen::Vector3d(v->as_array()[0], v->as_array()[1], v->as_array()[2]);
  }
  if (const sdk::ParamValue* v = value_of(pose, "rpy_deg")) {
    rpy = Eigen::Vector3d(v->as_array()[0], v->as_array()[1], v->as_array()[2]);
  }
  return pose_from_translation_rpy_deg(t, rpy);
}

Rig rig_of(const DocNode& e) {
  using config::double_at;
  using config::int_at;
  using config::map_at;
  using config::string_at;
  Rig rig;
  rig.rig_version = static_cast<int>(int_at(e, "rig_version"));
  rig.name = string_at(e, "name");
  for (const auto& item : e.at("cameras").items) {
    Camera c;
    c.name = string_at(item, "name");
    c.model = string_at(item, "model");
    c.params = config::param_set_of(map_at(item, "params"));
    c.width = static_cast<int>(int_at(item, "width"));
    c.height = static_cast<int>(int_at(item, "height"));
    c.T_base_cam = pose_of(map_at(item, "T_base_cam"));
    c.time_offset_s = double_at(item, "time_offset_s");
    c.location = item.location;
    rig.cameras.push_back(std::move(c));
  }
  const DocNode& bev = map_at(e, "bev");
  rig.bev.width_px = static_cast<int>(int_at(bev, "width_px"));
  rig.bev.height_px = static_cast<int>(int_at(bev, "height_px"));
  rig.bev.metres_per_pixel = double_at(bev, "metres_per_pixel");
  if (const sdk::ParamValue* base = value_of(bev, "base_link_px")) {
    rig.bev.base_link_px = Eigen::Vector2d(base->as_array()[0], base->as_array()[1]);
  } else {
    rig.bev.base_link_px =
        Eigen::Vector2d((rig.bev.width_px - 1) / 2.0, (rig.bev.height_px - 1) / 2.0);
  }
  if (const DocNode* imu = e.find("imu")) {
    rig.imu = Imu{pose_of(map_at(*imu, "T_base_imu")), double_at(*imu, "time_offset_s")};
  }
  if (const DocNode* w = e.find("wheels")) {
    Wheels wheels;
    const auto& radii = config::array_at(*w, "radii_m");
    for (size_t i = 0; i < wheels.radii_m.size(); ++i) {
      wheels.radii_m[i] = radii[i];
    }
    wheels.ticks_per_revolution = int_at(*w, "ticks_per_revolution");
    wheels.front_track_m = double_at(*w, "front_track_m");
    wheels.rear_track_m = double_at(*w, "rear_track_m");
    wheels.wheelbase_m = double_at(*w, "wheelbase_m");
    wheels.time_offset_s = double_at(*w, "time_offset_s");
    rig.wheels = wheels;
  }
  if (const DocNode* pose = e.find("T_base_vehicle")) {
    rig.T_base_vehicle = pose_of(*pose);
  }
  return rig;
}

}  // namespace

LoadedRig load_rig(const std::string& path, const std::vector<config::Override>& overrides,
                   const config::PluginSchemas* schemas, const RigLoadOptions& options) {
  return load_rig_text(config::read_source_file(path), path, overrides, schemas, options);
}

LoadedRig load_rig_text(const std::string& text, const std::string& file,
                        const std::vector<config::Override>& overrides,
                        const config::PluginSchemas* schemas, const RigLoadOptions& options) {
  std::vector<Problem> problems;
  DocNode root = config::parse_document(text, file);
  for (const auto& o : overrides) {
    config::apply_override(o, rig_schema(), &root, &problems);
  }

  config::ValidationContext context;
  context.schemas = schemas;
  context.base_dir = config::directory_of(file);
  context.working_dir = context.base_dir;
  if (options.accept_unknown_camera_models) {
    context.lenient_families.push_back(AVM_FAMILY_CAMERA_MODEL);
  }
  config::ValidationResult result = config::validate_document(root, rig_schema(), context);
  problems.insert(problems.end(), result.problems.begin(), result.problems.end());
  RigChecks(schemas, &problems).run(&result.effective);
  if (!problems.empty()) {
    config::sort_problems(&problems);
    throw config::ConfigError(std::move(problems));
  }
  LoadedRig loaded;
  loaded.rig = rig_of(result.effective);
  loaded.file = file;
  loaded.effective = std::move(result.effective);
  loaded.warnings = std::move(result.warnings);
  return loaded;
}

std::string print_rig(const LoadedRig& loaded) {
  return "# avm-slam effective rig: every key, defaults filled in.\n" +
         config::emit_document(loaded.effective);
}

}  // namespace avm::rig
