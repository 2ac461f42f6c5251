// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Options of the classical BEV segmenter (classical_segmenter.h): plain data, every field with
// its default and unit. Lengths are on the floor [m], so the same options serve any BEV scale;
// `metres_per_pixel` is the input BEV's scale (the rig's, when the plugin has one).
// validate_options() returns every problem, each naming the plugin parameter key.
#ifndef AVM_PLUGINS_SEGMENTERS_CLASSICAL_CLASSICAL_OPTIONS_H_
#define AVM_PLUGINS_SEGMENTERS_CLASSICAL_CLASSICAL_OPTIONS_H_

#include <cstdint>
#include <string>
#include <vector>

namespace avm::seg {

// Class ids written into the label image (DESIGN.md §5 defaults).
struct ClassIds {
  uint8_t background = 0;
  uint8_t lane_line = 1;
  uint8_t slot_line = 2;
  uint8_t zebra = 3;
  uint8_t arrow = 4;
  uint8_t other_paint = 5;
  uint8_t ignore = 255;  // pixels outside every camera (BGR exactly 0, 0, 0)
};

struct ClassicalOptions {
  // Input BEV scale [m/px].
  double metres_per_pixel = 0.010524;
  // Processing resolution as a fraction of the input (0.1–1]; components and their classes are
  // found at this resolution.
  double scale = 0.5;
  // With true, each input pixel is thresholded again at full resolution against the upsampled
  // floor level and takes the class of the component under it (sharp boundaries); with false
  // the processing-resolution labels are upsampled by nearest neighbour.
  bool full_resolution_boundaries = true;

  // Paint mask: paint is brighter than the local floor level, the grey opening of the image with
  // a square of `floor_window_m` (wider than any paint stroke).
  double floor_window_m = 0.8;     // [m]
  double threshold_ratio = 0.2;    // paint > floor · (1 + ratio) ...
  double threshold_offset = 12.0;  // ... and paint > floor + offset [grey levels]
  // With full_resolution_boundaries, an input pixel next to a component is paint when brighter
  // than floor · (1 + boundary_ratio) and floor + threshold_offset / 2.
  double boundary_ratio = 0.2;
  // Mask parts holding a square this wide are removed (no paint stroke is that wide; an arrow's
  // head holds a 0.5 m square) [m].
  double blob_width_m = 0.7;
  // A component is kept when its brightest pixel exceeds floor · (1 + seed_ratio) (hysteresis).
  double seed_ratio = 0.3;
  // Paint has sharp edges: mean boundary gradient / mean contrast inside [1/m] at least this.
  double min_edge_sharpness = 5.0;

  // Components.
  double min_area_m2 = 0.03;             // [m²] smaller components are background
  double max_stroke_width_m = 0.75;      // [m] a component with a wider inscribed disc is not paint
  double line_max_width_m = 0.30;        // [m] thin strokes (lane and slot lines, glyphs) below
  double stripe_max_width_m = 0.6;       // [m] wide stripes (zebra, stop line) below
  double line_min_length_m = 1.2;        // [m] a line is at least this long
  double arrow_min_length_m = 3.8;       // [m] arrows are 4.5–5.5 m long ...
  double arrow_max_width_m = 2.6;        // [m] ... at most 2.3 m wide (a turn arm) ...
  double arrow_min_head_m = 0.55;        // [m] ... with a 0.9 m head (inscribed disc 0.6 m)
  double arrow_shaft_min_m = 0.29;       // [m] a line along the aisle this wide is a 0.3 m shaft
  double slot_pitch_min_m = 2.0;         // [m] lateral spacing of parallel slot separators ...
  double slot_pitch_max_m = 3.9;         // [m] ... (2.5 m slots at 90°–45°)
  double slot_max_length_m = 8.0;        // [m] separators are at most 5.3 / sin 45° long
  double zebra_spacing_min_m = 0.6;      // [m] lateral spacing of neighbouring zebra stripes ...
  double zebra_spacing_max_m = 2.0;      // [m] ... (0.9 m pitch; one stripe may be hidden)
  double glyph_spacing_max_m = 1.0;      // [m] centres of neighbouring glyphs (0.58 m advance)
  double aisle_tolerance_deg = 20.0;     // [deg] lines further from the aisle's axis are slot lines
  double parallel_tolerance_deg = 10.0;  // [deg] "parallel" for neighbour rules

  ClassIds ids;
};

// Every problem with `options`, each naming its parameter key; empty when valid.
std::vector<std::string> validate_options(const ClassicalOptions& options);

// Throws std::invalid_argument with every problem of validate_options() joined by "; ".
void check_options(const ClassicalOptions& options);

}  // namespace avm::seg

#endif  // AVM_PLUGINS_SEGMENTERS_CLASSICAL_CLASSICAL_OPTIONS_H_
