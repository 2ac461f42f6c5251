// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `lut_stitcher` plugin: LutStitcher (lut_stitcher.h) behind the SDK's StitcherPlugin.
// Inputs at create: the run's rig (cameras with their models and T_base_cam, the BEV
// geometry; required), the parameters below, optional mask images. stitch(images, count)
// takes the rig's cameras in rig order (BGR8, the rig's sizes) and returns a BGR8 view of the
// BEV, owned by the instance and valid until its next call; the view's stamp is the first
// image's. Thread-safety: one caller at a time; uses at most the thread budget.
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"
#include "plugins/avm/lut_stitcher/homography_file.h"
#include "plugins/avm/lut_stitcher/lut_stitcher.h"

namespace {

using avm::sdk::ParamSpec;

Eigen::Isometry3d isometry_of(const avm_pose& pose) {
  const Eigen::Quaterniond q(pose.rotation_xyzw[3], pose.rotation_xyzw[0], pose.rotation_xyzw[1],
                             pose.rotation_xyzw[2]);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(pose.translation[0], pose.translation[1], pose.translation[2]);
  return T;
}

cv::Mat read_mask(const std::string& path, const std::string& key) {
  cv::Mat image = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (image.empty()) {
    throw avm::sdk::invalid_argument("parameter '" + key + "': cannot read PNG '" + path + "'");
  }
  return image;
}

class LutStitcherPlugin final : public avm::sdk::StitcherPlugin {
 public:
  explicit LutStitcherPlugin(const avm::sdk::PluginContext& context) : StitcherPlugin(context) {
    const avm::sdk::Rig* the_rig = rig();
    if (the_rig == nullptr) {
      throw avm::sdk::invalid_argument(
          "stitcher 'lut_stitcher' needs the run's rig (cameras and BEV geometry)");
    }
    if (the_rig->cameras.empty()) {
      throw avm::sdk::invalid_argument("stitcher 'lut_stitcher': the rig has no cameras");
    }
    avm::stitch::StitcherOptions options;
    options.regions.rule = params().get_string("region_rule") == "axis_angle"
                               ? avm::stitch::RegionRule::kAxisAngle
                               : avm::stitch::RegionRule::kSectors;
    options.regions.blend_width_m = params().get_double("blend_width_m");
    options.regions.ego.length_m = params().get_double("ego_length_m");
    options.regions.ego.width_m = params().get_double("ego_width_m");
    options.regions.ego.rear_overhang_m = params().get_double("ego_rear_overhang_m");
    options.gain_compensation = params().get_bool("gain_compensation");
    options.gains.smoothing = params().get_double("gain_smoothing");
    options.gains.noise_stddev = params().get_double("gain_noise_stddev");
    options.gains.prior_stddev = params().get_double("gain_prior_stddev");
    options.threads = context.thread_budget();

    std::vector<std::string> names;
    for (const avm::sdk::RigCamera& c : the_rig->cameras) {
      names.push_back(c.name);
    }
    std::vector<avm::stitch::UndistortedHomography> homographies;
    if (params().get_string("geometry") == "homography") {
      const std::string& path = params().get_string("homographies");
      if (path.empty()) {
        throw avm::sdk::invalid_argument(
            "parameter 'homographies': required when geometry is 'homography'");
      }
      try {
        homographies = avm::stitch::read_homography_file(path, names);
      } catch (const std::invalid_argument& e) {
        throw avm::sdk::invalid_argument(std::string("parameter 'homographies': ") + e.what());
      }
    }

    std::vector<avm::stitch::CameraGeometry> cameras;
    for (size_t i = 0; i < the_rig->cameras.size(); ++i) {
      const avm::sdk::RigCamera& rc = the_rig->cameras[i];
      models_.push_back(host().create(AVM_FAMILY_CAMERA_MODEL, rc.model, rc.model_params));
      const avm::sdk::CameraModel model(
          models_.back().instance(),
          static_cast<const avm_camera_model_table*>(models_.back().table()));
      avm::stitch::CameraGeometry g;
      g.name = rc.name;
      g.width = rc.width;
      g.height = rc.height;
      g.project = [model](const double* p, size_t n, double* uv, uint8_t* valid) {
        model.project(p, n, uv, valid);
      };
      g.T_base_cam = isometry_of(rc.T_base_cam);
      if (!homographies.empty()) {
        g.homography = homographies[i];
      }
      cameras.push_back(std::move(g));
    }

    avm::stitch::RegionInputs inputs;
    if (!params().get_string("ego_mask").empty()) {
      inputs.ego_mask = read_mask(params().get_string("ego_mask"), "ego_mask");
    }
    for (const char* key : {"region_masks_dir", "blend_weights_dir"}) {
      const std::string& dir = params().get_string(key);
      if (dir.empty()) {
        continue;
      }
      std::vector<cv::Mat>& list =
          std::string(key) == "region_masks_dir" ? inputs.region_masks : inputs.blend_weights;
      for (const std::string& name : names) {
        std::string path = dir;
        path += "/";
        path += name;
        path += ".png";
        list.push_back(read_mask(path, key));
      }
    }
    try {
      stitcher_ = std::make_unique<avm::stitch::LutStitcher>(std::move(cameras), the_rig->bev,
                                                             options, inputs);
    } catch (const std::invalid_argument& e) {
      throw avm::sdk::invalid_argument(std::string("stitcher 'lut_stitcher': ") + e.what());
    }
  }

  static avm::sdk::PluginInfo info() {
    return {
        "lut_stitcher",
        "1.0.0",
        "AVM stitcher: per-camera lookup table (extrinsics or Eq. 1 homographies), blend bands, "
        "gain compensation",
        {ParamSpec::Enum("geometry", "extrinsics", {"extrinsics", "homography"},
                         "extrinsics: rig camera models + T_base_cam; homography: per-camera H, "
                         "K_u and size from 'homographies'"),
         ParamSpec::Path("homographies", "",
                         "YAML file of per-camera H (undistorted -> BEV), K_u and size "
                         "(plugins/avm/lut_stitcher/homography_file.h)"),
         ParamSpec::Enum("region_rule", "sectors", {"sectors", "axis_angle"},
                         "sectors: ego-rectangle diagonals; axis_angle: camera seeing the point "
                         "nearest its optical axis"),
         ParamSpec::Double("blend_width_m", 0.4, "m", "width of the blend band at region borders")
             .range(0.0, 5.0),
         ParamSpec::Double("ego_length_m", 4.8, "m", "ego footprint length; 0 = no ego mask")
             .range(0.0, 30.0),
         ParamSpec::Double("ego_width_m", 1.84, "m", "ego footprint width; 0 = no ego mask")
             .range(0.0, 10.0),
         ParamSpec::Double("ego_rear_overhang_m", 1.0, "m",
                           "rear bumper's distance behind base_link")
             .range(-30.0, 30.0),
         ParamSpec::Path("ego_mask", "",
                         "PNG of the BEV's size, nonzero = ego (replaces the "
                         "footprint)"),
         ParamSpec::Path("region_masks_dir", "",
                         "folder of <camera>.png region masks (BEV size, nonzero = region)"),
         ParamSpec::Path("blend_weights_dir", "",
                         "folder of <camera>.png blend weights (BEV size, 0-255; replace regions)"),
         ParamSpec::Bool("gain_compensation", true, "per-frame per-camera gains from the bands"),
         ParamSpec::Double("gain_smoothing", 0.0, "", "g = s g_prev + (1 - s) g_new")
             .range(0.0, 0.99),
         ParamSpec::Double("gain_noise_stddev", 3.0, "grey levels",
                           "sigma_n: tolerated band intensity difference")
             .range(0.01, 255.0),
         ParamSpec::Double("gain_prior_stddev", 0.1, "", "sigma_g: prior spread of gains around 1")
             .range(0.001, 10.0)}};
  }

  avm_image_view stitch(const avm_image_view* images, size_t count) override {
    try {
      stitcher_->stitch(images, count);
    } catch (const std::invalid_argument& e) {
      throw avm::sdk::invalid_argument(e.what());
    }
    const cv::Mat& bev = stitcher_->bev();
    return avm_image_view{images[0].stamp_ns, bev.cols, bev.rows, static_cast<int32_t>(bev.step[0]),
                          AVM_PIXEL_BGR8,     bev.data};
  }

 private:
  std::vector<avm::sdk::HostInstance> models_;
  std::unique_ptr<avm::stitch::LutStitcher> stitcher_;
};

}  // namespace

AVM_REGISTER_PLUGIN(LutStitcherPlugin)
