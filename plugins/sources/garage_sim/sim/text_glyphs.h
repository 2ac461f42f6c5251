// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Painted floor text ("SLOW", "EXIT", "P", ...) as polygons of a 3 × 5 block font: each glyph
// row's runs of set cells become one rectangle, so a glyph is a few abutting, non-overlapping
// rectangles. Built in the text's frame as a driver reads it: x = the letters' up direction
// (the direction of travel), y to the left; letters run towards −y (the driver's right); the
// bounding box is centred on the origin. Letters are elongated along x like real floor text
// (see text_polygons for the proportions). Pure functions; thread-safe.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_TEXT_GLYPHS_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_TEXT_GLYPHS_H_

#include <string>
#include <vector>

#include "plugins/sources/garage_sim/sim/world.h"

namespace avm::sim {

// True if every character of `text` has a glyph (A–Z subset: E I L O P S T W X, digits 0–9).
bool text_supported(const std::string& text);

// The text's rectangles (counter-clockwise): letters `height_m` tall along x, each cell
// height_m / 5 long and 0.375 · height_m / 5 wide, letters 1.3 cells apart. Characters
// without a glyph are skipped.
std::vector<Polygon> text_polygons(const std::string& text, double height_m);

// The text's width along y [m] for `height_m`.
double text_width(const std::string& text, double height_m);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_TEXT_GLYPHS_H_
