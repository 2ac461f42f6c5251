// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `classical` segmenter plugin: BGR8 (or GRAY8) BEV -> LABEL8 class ids (DESIGN.md §5: 0
// background, 1 lane line, 2 parking-slot line, 3 zebra crossing, 4 arrow, 5 other paint, 255
// unseen) by the classical chain of classical_segmenter.h. The BEV scale is the rig's
// (bev.metres_per_pixel) when the host gives one, and then the input must have the rig's BEV
// size; without a rig it is the `metres_per_pixel` parameter and any size is accepted. An
// unseen BEV pixel is exactly (0, 0, 0). The label image is plugin-owned, valid until the next
// call. Single-threaded; one instance per thread (the host's rule).
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "avm/sdk/sdk.h"
#include "plugins/segmenters/classical/classical_segmenter.h"

namespace {

using avm::sdk::ParamSpec;

class ClassicalSegmenterPlugin final : public avm::sdk::SegmenterPlugin {
 public:
  explicit ClassicalSegmenterPlugin(const avm::sdk::PluginContext& context)
      : SegmenterPlugin(context), segmenter_(make_segmenter()) {}

  static avm::sdk::PluginInfo info() {
    const avm::seg::ClassicalOptions d;
    return {
        "classical",
        "0.1.0",
        "BEV paint segmentation: local threshold, connected components, shape rules in metres",
        {ParamSpec::Double("metres_per_pixel", d.metres_per_pixel, "m/px",
                           "BEV scale when the host gives no rig (the rig's wins)")
             .range(1e-4, 1.0),
         ParamSpec::Double("scale", d.scale, "", "processing resolution / input resolution")
             .range(0.1, 1.0),
         ParamSpec::Bool("full_resolution_boundaries", d.full_resolution_boundaries,
                         "threshold again at input resolution (else nearest upsampling)"),
         ParamSpec::Double("floor_window_m", d.floor_window_m, "m",
                           "floor level: grey opening with a square this wide")
             .range(0.05, 10.0),
         ParamSpec::Double("blob_width_m", d.blob_width_m, "m",
                           "mask parts holding a square this wide are removed (not paint)")
             .range(0.01, 10.0),
         ParamSpec::Double("threshold_ratio", d.threshold_ratio, "",
                           "paint is brighter than floor * (1 + ratio)")
             .range(0.0, 5.0),
         ParamSpec::Double("threshold_offset", d.threshold_offset, "grey",
                           "and brighter than floor + offset")
             .range(0.0, 255.0),
         ParamSpec::Double("boundary_ratio", d.boundary_ratio, "",
                           "input pixels next to a component: paint above floor * (1 + this)")
             .range(0.0, 5.0),
         ParamSpec::Double("seed_ratio", d.seed_ratio, "",
                           "a component's brightest pixel exceeds floor * (1 + seed_ratio)")
             .range(0.0, 5.0),
         ParamSpec::Double("min_edge_sharpness", d.min_edge_sharpness, "1/m",
                           "boundary gradient / contrast at least this (0: off)")
             .range(0.0, 1000.0),
         ParamSpec::Double("min_area_m2", d.min_area_m2, "m^2", "smaller components: background")
             .range(0.0, 100.0),
         ParamSpec::Double("max_stroke_width_m", d.max_stroke_width_m, "m",
                           "a component with a wider inscribed disc is not paint")
             .range(0.01, 10.0),
         ParamSpec::Double("line_max_width_m", d.line_max_width_m, "m",
                           "mean stroke width of lines and glyphs at most")
             .range(0.01, 5.0),
         ParamSpec::Double("stripe_max_width_m", d.stripe_max_width_m, "m",
                           "mean stroke width of zebra stripes and stop lines at most")
             .range(0.01, 5.0),
         ParamSpec::Double("line_min_length_m", d.line_min_length_m, "m", "a line is this long")
             .range(0.01, 100.0),
         ParamSpec::Double("arrow_min_length_m", d.arrow_min_length_m, "m", "an arrow is this long")
             .range(0.1, 100.0),
         ParamSpec::Double("arrow_max_width_m", d.arrow_max_width_m, "m",
                           "an arrow is at most this wide")
             .range(0.1, 100.0),
         ParamSpec::Double("arrow_min_head_m", d.arrow_min_head_m, "m",
                           "an arrow's head holds a disc this wide")
             .range(0.01, 10.0),
         ParamSpec::Double("arrow_shaft_min_m", d.arrow_shaft_min_m, "m",
                           "a lone line along the aisle this wide (inscribed disc) is a shaft")
             .range(0.01, 10.0),
         ParamSpec::Double("slot_pitch_min_m", d.slot_pitch_min_m, "m",
                           "slot separators' lateral spacing at least")
             .range(0.1, 100.0),
         ParamSpec::Double("slot_pitch_max_m", d.slot_pitch_max_m, "m",
                           "slot separators' lateral spacing at most")
             .range(0.1, 100.0),
         ParamSpec::Double("slot_max_length_m", d.slot_max_length_m, "m",
                           "a slot separator is at most this long")
             .range(0.1, 100.0),
         ParamSpec::Double("zebra_spacing_min_m", d.zebra_spacing_min_m, "m",
                           "zebra stripes' lateral spacing at least")
             .range(0.01, 10.0),
         ParamSpec::Double("zebra_spacing_max_m", d.zebra_spacing_max_m, "m",
                           "zebra stripes' lateral spacing at most")
             .range(0.01, 10.0),
         ParamSpec::Double("glyph_spacing_max_m", d.glyph_spacing_max_m, "m",
                           "text: neighbouring glyphs' centres at most this far apart")
             .range(0.01, 10.0),
         ParamSpec::Double("aisle_tolerance_deg", d.aisle_tolerance_deg, "deg",
                           "lines further from the aisle's axis (the longest line) are slot lines")
             .range(0.1, 89.9),
         ParamSpec::Double("parallel_tolerance_deg", d.parallel_tolerance_deg, "deg",
                           "neighbours this close in direction are parallel")
             .range(0.1, 44.9)}};
  }

  avm_image_view segment(const avm_image_view& bev) override {
    if (bev.format != AVM_PIXEL_BGR8 && bev.format != AVM_PIXEL_GRAY8) {
      throw avm::sdk::invalid_argument(
          "segmenter 'classical': input must be BGR8 or GRAY8, got format " +
          std::to_string(bev.format));
    }
    if (rig() != nullptr &&
        (bev.width != rig()->bev.width_px || bev.height != rig()->bev.height_px)) {
      throw avm::sdk::invalid_argument("segmenter 'classical': input " + std::to_string(bev.width) +
                                       "x" + std::to_string(bev.height) + " is not the rig's BEV " +
                                       std::to_string(rig()->bev.width_px) + "x" +
                                       std::to_string(rig()->bev.height_px));
    }
    const bool grey = bev.format == AVM_PIXEL_GRAY8;
    const cv::Mat image(bev.height, bev.width, grey ? CV_8UC1 : CV_8UC3,
                        const_cast<uint8_t*>(bev.data), static_cast<size_t>(bev.stride_bytes));
    if (grey) {
      cv::cvtColor(image, grey_as_bgr_, cv::COLOR_GRAY2BGR);  // a grey stitcher's BEV
    }
    const cv::Mat& labels = segmenter_->segment(grey ? grey_as_bgr_ : image);
    return avm_image_view{bev.stamp_ns,     labels.cols,
                          labels.rows,      static_cast<int32_t>(labels.step[0]),
                          AVM_PIXEL_LABEL8, labels.data};
  }

 private:
  std::unique_ptr<avm::seg::ClassicalSegmenter> make_segmenter() const {
    avm::seg::ClassicalOptions o;
    o.metres_per_pixel =
        rig() != nullptr ? rig()->bev.metres_per_pixel : params().get_double("metres_per_pixel");
    o.scale = params().get_double("scale");
    o.full_resolution_boundaries = params().get_bool("full_resolution_boundaries");
    o.floor_window_m = params().get_double("floor_window_m");
    o.blob_width_m = params().get_double("blob_width_m");
    o.threshold_ratio = params().get_double("threshold_ratio");
    o.threshold_offset = params().get_double("threshold_offset");
    o.boundary_ratio = params().get_double("boundary_ratio");
    o.seed_ratio = params().get_double("seed_ratio");
    o.min_edge_sharpness = params().get_double("min_edge_sharpness");
    o.min_area_m2 = params().get_double("min_area_m2");
    o.max_stroke_width_m = params().get_double("max_stroke_width_m");
    o.line_max_width_m = params().get_double("line_max_width_m");
    o.stripe_max_width_m = params().get_double("stripe_max_width_m");
    o.line_min_length_m = params().get_double("line_min_length_m");
    o.arrow_min_length_m = params().get_double("arrow_min_length_m");
    o.arrow_max_width_m = params().get_double("arrow_max_width_m");
    o.arrow_min_head_m = params().get_double("arrow_min_head_m");
    o.arrow_shaft_min_m = params().get_double("arrow_shaft_min_m");
    o.slot_pitch_min_m = params().get_double("slot_pitch_min_m");
    o.slot_pitch_max_m = params().get_double("slot_pitch_max_m");
    o.slot_max_length_m = params().get_double("slot_max_length_m");
    o.zebra_spacing_min_m = params().get_double("zebra_spacing_min_m");
    o.zebra_spacing_max_m = params().get_double("zebra_spacing_max_m");
    o.glyph_spacing_max_m = params().get_double("glyph_spacing_max_m");
    o.aisle_tolerance_deg = params().get_double("aisle_tolerance_deg");
    o.parallel_tolerance_deg = params().get_double("parallel_tolerance_deg");
    try {
      return std::make_unique<avm::seg::ClassicalSegmenter>(o);
    } catch (const std::invalid_argument& e) {
      throw avm::sdk::invalid_argument(std::string("segmenter 'classical': ") + e.what());
    }
  }

  std::unique_ptr<avm::seg::ClassicalSegmenter> segmenter_;
  cv::Mat grey_as_bgr_;  // a GRAY8 input, as BGR8
};

}  // namespace

AVM_REGISTER_PLUGIN(ClassicalSegmenterPlugin)
