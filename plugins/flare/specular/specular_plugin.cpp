// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `specular` flare remover: SpecularLayerRemover (specular_layer.h) behind the SDK's
// FlareRemoverPlugin. Needs the run's rig at create (its BEV geometry, and the cameras' BEV
// positions from T_base_cam); takes BGR8 BEV frames of the rig's BEV size and returns the
// cleaned BEV (BGR8) and the mask of removed flares (GRAY8, 255 = flare), both views into
// memory the instance owns, valid until its next call. Single-threaded; deterministic.
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"
#include "plugins/flare/specular/specular_layer.h"

namespace {

using avm::flare::SpecularGeometry;
using avm::flare::SpecularLayerRemover;
using avm::flare::SpecularOptions;

SpecularOptions options_from(const avm::sdk::Params& p) {
  SpecularOptions o;
  o.processing_resolution_m = p.get_double("processing_resolution_m");
  o.gamma = p.get_double("gamma");
  o.floor_window_m = p.get_double("floor_window_m");
  o.smooth_sigma_m = p.get_double("smooth_sigma_m");
  o.edge_ratio = p.get_double("edge_ratio");
  o.edge_radius_m = p.get_double("edge_radius_m");
  o.paint_window_m = p.get_double("paint_window_m");
  o.paint_ratio = p.get_double("paint_ratio");
  o.background_window_m = p.get_double("background_window_m");
  o.radial_window_m = p.get_double("radial_window_m");
  o.radial_close_m = p.get_double("radial_close_m");
  o.angular_window_deg = p.get_double("angular_window_deg");
  o.flare_ratio = p.get_double("flare_ratio");
  o.seed_ratio = p.get_double("seed_ratio");
  o.max_sharp_fraction = p.get_double("max_sharp_fraction");
  o.min_area_m2 = p.get_double("min_area_m2");
  o.paint_gloss = p.get_double("paint_gloss");
  o.paint_contrast = p.get_double("paint_contrast");
  o.invalid_level = static_cast<int>(p.get_int("invalid_level"));
  const std::vector<std::string> problems = avm::flare::validate(o);
  if (!problems.empty()) {
    std::string message;
    for (const std::string& s : problems) {
      message += (message.empty() ? "parameter '" : "; parameter '") + s.substr(0, s.find(':')) +
                 "'" + s.substr(s.find(':'));
    }
    throw avm::sdk::invalid_argument(message);
  }
  return o;
}

SpecularGeometry geometry_from(const avm::sdk::Rig* rig) {
  if (rig == nullptr) {
    throw avm::sdk::invalid_argument(
        "flare remover 'specular' needs the run's rig (cameras and BEV geometry)");
  }
  SpecularGeometry g;
  g.width_px = rig->bev.width_px;
  g.height_px = rig->bev.height_px;
  g.metres_per_pixel = rig->bev.metres_per_pixel;
  if (g.width_px <= 0 || g.height_px <= 0 || !(g.metres_per_pixel > 0)) {
    throw avm::sdk::invalid_argument("flare remover 'specular': the rig's BEV geometry is empty (" +
                                     std::to_string(g.width_px) + "x" +
                                     std::to_string(g.height_px) + " px)");
  }
  for (const avm::sdk::RigCamera& camera : rig->cameras) {
    g.cameras_px.push_back(rig->bev.pixel_from_base(camera.T_base_cam.translation[0],
                                                    camera.T_base_cam.translation[1]));
  }
  return g;
}

class SpecularFlareRemover final : public avm::sdk::FlareRemoverPlugin {
 public:
  explicit SpecularFlareRemover(const avm::sdk::PluginContext& context)
      : FlareRemoverPlugin(context), remover_(options_from(params()), geometry_from(rig())) {}

  static avm::sdk::PluginInfo info() {
    using avm::sdk::ParamSpec;
    const SpecularOptions d;
    return {
        "specular",
        "0.1.0",
        "removes ceiling-lamp floor reflections by subtracting an estimated smooth specular layer",
        {ParamSpec::Double("processing_resolution_m", d.processing_resolution_m, "m/px",
                           "grid on which the floor and specular layers are estimated")
             .range(0.002, 0.5),
         ParamSpec::Double("gamma", d.gamma, "",
                           "camera encoding gamma: value = 255 * linear^(1/gamma); 1 = linear")
             .range(1.0, 4.0),
         ParamSpec::Double("floor_window_m", d.floor_window_m, "m",
                           "side of the opening of the background that estimates the diffuse floor")
             .range(0.1, 20.0),
         ParamSpec::Double("smooth_sigma_m", d.smooth_sigma_m, "m",
                           "sigma of the Gaussian smoothing of the paint-free background")
             .range(0.001, 2.0),
         ParamSpec::Double(
             "edge_ratio", d.edge_ratio, "",
             "a pixel is a sharp (paint) edge where |lin - blur(lin)| > edge_ratio * blur(lin)")
             .range(0.001, 10.0),
         ParamSpec::Double("edge_radius_m", d.edge_radius_m, "m",
                           "paint is sought only this close to a sharp edge")
             .range(0.0, 2.0),
         ParamSpec::Double("paint_window_m", d.paint_window_m, "m",
                           "median window against which paint (clearly brighter cells) is found")
             .range(0.05, 10.0),
         ParamSpec::Double("paint_ratio", d.paint_ratio, "",
                           "paint: grey > (1 + paint_ratio) * local median + 2")
             .range(0.01, 10.0),
         ParamSpec::Double("background_window_m", d.background_window_m, "m",
                           "median window estimating the paint-free floor + flare background")
             .range(0.05, 10.0),
         ParamSpec::Double("radial_window_m", d.radial_window_m, "m",
                           "background: opening along each camera's rays (flares streak along "
                           "them, paint crosses them); 0 = a square median instead")
             .range(0.0, 10.0),
         ParamSpec::Double("radial_close_m", d.radial_close_m, "m",
                           "closing along the rays before that opening (fills dark dips); 0 = off")
             .range(0.0, 2.0),
         ParamSpec::Double("angular_window_deg", d.angular_window_deg, "deg",
                           "floor: opening of the background across each camera's azimuth "
                           "(streaks are narrow in azimuth); 0 = the square of floor_window_m")
             .range(0.0, 179.0),
         ParamSpec::Double("flare_ratio", d.flare_ratio, "",
                           "flare where the specular term exceeds this fraction of the diffuse")
             .range(0.01, 10.0),
         ParamSpec::Double("seed_ratio", d.seed_ratio, "",
                           "a kept flare region reaches specular > seed_ratio * floor somewhere")
             .range(0.01, 10.0),
         ParamSpec::Double(
             "max_sharp_fraction", d.max_sharp_fraction, "",
             "regions with a larger fraction of their boundary at sharp edges are paint")
             .range(0.0, 1.0),
         ParamSpec::Double("min_area_m2", d.min_area_m2, "m^2", "smaller flare regions are dropped")
             .range(0.0, 100.0),
         ParamSpec::Double(
             "paint_gloss", d.paint_gloss, "",
             "specular weight of paint relative to bare floor, as subtracted (1 = as floor)")
             .range(0.0, 1.0),
         ParamSpec::Double("paint_contrast", d.paint_contrast, "",
                           "diffuse level of paint relative to bare floor (linear units)")
             .range(1.01, 20.0),
         ParamSpec::Int("invalid_level", d.invalid_level, "grey",
                        "pixels whose every channel is at or below this are unseen")
             .range(0, 254)}};
  }

  avm::sdk::FlareRemoval remove(const avm_image_view& bev) override {
    if (bev.format != AVM_PIXEL_BGR8) {
      throw avm::sdk::invalid_argument("flare remover 'specular': input must be BGR8, got format " +
                                       std::to_string(bev.format));
    }
    const cv::Mat in(bev.height, bev.width, CV_8UC3, const_cast<uint8_t*>(bev.data),
                     static_cast<size_t>(bev.stride_bytes));
    try {
      remover_.remove(in);
    } catch (const std::invalid_argument& e) {
      throw avm::sdk::invalid_argument(e.what());
    }
    avm::sdk::FlareRemoval out;
    out.bev = view_of(remover_.cleaned(), AVM_PIXEL_BGR8, bev.stamp_ns);
    out.mask = view_of(remover_.mask(), AVM_PIXEL_GRAY8, bev.stamp_ns);
    return out;
  }

 private:
  static avm_image_view view_of(const cv::Mat& m, avm_pixel_format format, int64_t stamp_ns) {
    return avm_image_view{stamp_ns, m.cols, m.rows, static_cast<int32_t>(m.step[0]),
                          format,   m.data};
  }

  SpecularLayerRemover remover_;
};

}  // namespace

AVM_REGISTER_PLUGIN(SpecularFlareRemover)
