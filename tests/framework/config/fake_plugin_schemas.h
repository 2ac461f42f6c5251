// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// A fixed PluginSchemas for the configuration and rig tests: a few plugins per family with
// parameter declarations of every type, and ConfigError → message lines.
#ifndef AVM_TESTS_FRAMEWORK_CONFIG_FAKE_PLUGIN_SCHEMAS_H_
#define AVM_TESTS_FRAMEWORK_CONFIG_FAKE_PLUGIN_SCHEMAS_H_

#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "framework/config/plugin_schemas.h"
#include "framework/config/problem.h"

namespace avm::config::testing {

class FakePluginSchemas final : public PluginSchemas {
 public:
  FakePluginSchemas() {
    using sdk::ParamSpec;
    add(AVM_FAMILY_MATCHER, "icp",
        {ParamSpec::Int("max_iter", 30, "", "iterations").range(1, 1000),
         ParamSpec::Double("tolerance", 1e-6, "m", "convergence threshold").range(0.0, 1.0),
         ParamSpec::Enum("metric", "point_to_point", {"point_to_point", "point_to_plane"},
                         "residual"),
         ParamSpec::Array("weights", -1, 2, {1.0, 1.0}, "", "per-class weight rows"),
         ParamSpec::Bool("verbose", false, "log each iteration")});
    add(AVM_FAMILY_MATCHER, "ndt", {ParamSpec::Double("resolution", 0.5, "m", "voxel size")});
    add(AVM_FAMILY_SOURCE, "garage_sim",
        {ParamSpec::Double("duration_s", 60.0, "s", "simulated time").range(0.1, 3600.0),
         ParamSpec::Path("map_file", "garage_map.yaml", "garage layout"),
         ParamSpec::StringList("sensors", {"cameras", "imu", "wheels"}, "what to simulate"),
         // What configs/default.yaml sets.
         ParamSpec::Path("rig", "", "true rig"), ParamSpec::Int("seed", 1, "", "seed"),
         ParamSpec::StringList("streams", {"bev"}, "streams"),
         ParamSpec::Double("target_length_m", 300.0, "m", "route length")});
    add(AVM_FAMILY_FUSION_MODE, "imu_wheel",
        {ParamSpec::Double("gyro_noise", 0.001, "rad/s", "gyro noise density").range(0.0, 1.0),
         ParamSpec::Bool("use_wheels", true, "fuse wheel odometry")});
    add(AVM_FAMILY_FUSION_MODE, "imu", {});
    add(AVM_FAMILY_STITCHER, "lut_stitcher",
        {ParamSpec::Array("K", 3, 3, {1, 0, 0, 0, 1, 0, 0, 0, 1}, "", "undistortion matrix"),
         ParamSpec::Int("blend_px", 8, "px", "seam blend width").range(0, 64)});
    add(AVM_FAMILY_SEGMENTER, "threshold", {ParamSpec::Int("level", 128, "", "grey level")});
    // What configs/default.yaml's front-end names.
    add(AVM_FAMILY_FLARE_REMOVER, "specular", {});
    add(AVM_FAMILY_SEGMENTER, "classical", {ParamSpec::Double("scale", 0.5, "", "resolution")});
    add(AVM_FAMILY_MATCHER, "icp_line", {ParamSpec::Int("max_iterations", 30, "", "iterations")});
    add(AVM_FAMILY_LOOP_DETECTOR, "spq", {ParamSpec::Double("min_score", 0.6, "", "accept")});
    add(AVM_FAMILY_CAMERA_MODEL, "pinhole",
        {ParamSpec::Double("fx", 800.0, "px", "focal length along u").range(1.0, 1e5),
         ParamSpec::Double("fy", 800.0, "px", "focal length along v").range(1.0, 1e5),
         ParamSpec::Double("cx", 639.5, "px", "principal point u"),
         ParamSpec::Double("cy", 479.5, "px", "principal point v"),
         ParamSpec::Double("k1", 0.0, "", "radial r^2"), ParamSpec::Double("k2", 0.0, "", "r^4"),
         ParamSpec::Double("p1", 0.0, "", "tangential"),
         ParamSpec::Double("p2", 0.0, "", "tangential"), ParamSpec::Double("k3", 0.0, "", "r^6"),
         ParamSpec::Int("width", 1280, "px", "image width").range(1, 16384),
         ParamSpec::Int("height", 960, "px", "image height").range(1, 16384),
         ParamSpec::Double("max_incidence_deg", 80.0, "deg", "valid cone").range(1.0, 89.0)});
    add(AVM_FAMILY_CAMERA_MODEL, "kannala_brandt",
        {ParamSpec::Double("fx", 330.0, "px", ""), ParamSpec::Double("fy", 330.0, "px", ""),
         ParamSpec::Double("cx", 639.5, "px", ""), ParamSpec::Double("cy", 479.5, "px", ""),
         ParamSpec::Double("k1", 0.0, "", ""), ParamSpec::Double("k2", 0.0, "", ""),
         ParamSpec::Double("k3", 0.0, "", ""), ParamSpec::Double("k4", 0.0, "", ""),
         ParamSpec::Int("width", 1280, "px", "").range(1, 16384),
         ParamSpec::Int("height", 960, "px", "").range(1, 16384)});
  }

  void add(avm_family family, const std::string& name, std::vector<sdk::ParamSpec> specs) {
    plugins_[{family, name}] = std::move(specs);
  }
  void remove(avm_family family, const std::string& name) { plugins_.erase({family, name}); }

  const std::vector<sdk::ParamSpec>* find(avm_family family,
                                          const std::string& name) const override {
    const auto it = plugins_.find({family, name});
    return it != plugins_.end() ? &it->second : nullptr;
  }
  std::vector<std::string> names(avm_family family) const override {
    std::vector<std::string> out;
    for (const auto& [key, specs] : plugins_) {
      if (key.first == family) {
        { out.push_back(key.second); }
      }
    }
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  std::map<std::pair<avm_family, std::string>, std::vector<sdk::ParamSpec>> plugins_;
};

// The message lines of the ConfigError `f` throws; {"no ConfigError"} when it throws none.
inline std::vector<std::string> problems_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    std::vector<std::string> lines;
    for (const auto& p : e.problems()) {
      { lines.push_back(p.to_string()); }
    }
    return lines;
  }
  return {"no ConfigError"};
}

}  // namespace avm::config::testing

#endif  // AVM_TESTS_FRAMEWORK_CONFIG_FAKE_PLUGIN_SCHEMAS_H_
