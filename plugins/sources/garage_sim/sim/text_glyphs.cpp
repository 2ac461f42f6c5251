// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/text_glyphs.h"

#include <array>

#include "plugins/sources/garage_sim/sim/marking_geometry.h"

namespace avm::sim {
namespace {

constexpr double kCellWidthRatio = 0.375;  // cell width / cell length
constexpr double kAdvanceCells = 4.3;      // glyph advance in cell widths (3 cells + spacing)

// Rows top to bottom, 3 bits each, most significant = leftmost column.
struct Glyph {
  char c;
  std::array<uint8_t, 5> rows;
};

constexpr std::array<Glyph, 19> kGlyphs = {{
    {'E', {7, 4, 7, 4, 7}}, {'I', {7, 2, 2, 2, 7}}, {'L', {4, 4, 4, 4, 7}}, {'O', {7, 5, 5, 5, 7}},
    {'P', {7, 5, 7, 4, 4}}, {'S', {7, 4, 7, 1, 7}}, {'T', {7, 2, 2, 2, 2}}, {'W', {5, 5, 5, 7, 5}},
    {'X', {5, 5, 2, 5, 5}}, {'0', {7, 5, 5, 5, 7}}, {'1', {2, 6, 2, 2, 7}}, {'2', {7, 1, 7, 4, 7}},
    {'3', {7, 1, 7, 1, 7}}, {'4', {5, 5, 7, 1, 1}}, {'5', {7, 4, 7, 1, 7}}, {'6', {7, 4, 7, 5, 7}},
    {'7', {7, 1, 1, 1, 1}}, {'8', {7, 5, 7, 5, 7}}, {'9', {7, 5, 7, 1, 7}},
}};

const Glyph* find_glyph(char c) {
  for (const Glyph& glyph : kGlyphs) {
    if (glyph.c == c) {
      return &glyph;
    }
  }
  return nullptr;
}

int glyph_count(const std::string& text) {
  int count = 0;
  for (char c : text) {
    count += find_glyph(c) != nullptr ? 1 : 0;
  }
  return count;
}

}  // namespace

bool text_supported(const std::string& text) {
  return !text.empty() && glyph_count(text) == static_cast<int>(text.size());
}

double text_width(const std::string& text, double height_m) {
  const int n = glyph_count(text);
  if (n == 0) {
    return 0.0;
  }
  const double cell_w = kCellWidthRatio * height_m / 5.0;
  return cell_w * (3.0 + kAdvanceCells * (n - 1));
}

std::vector<Polygon> text_polygons(const std::string& text, double height_m) {
  std::vector<Polygon> polygons;
  const double cell_l = height_m / 5.0;
  const double cell_w = kCellWidthRatio * cell_l;
  const double left = 0.5 * text_width(text, height_m);  // y of the text's left edge
  int k = 0;
  for (char c : text) {
    const Glyph* glyph = find_glyph(c);
    if (glyph == nullptr) {
      continue;
    }
    const double glyph_left = left - k * kAdvanceCells * cell_w;
    for (int r = 0; r < 5; ++r) {
      const double x_hi = (2.5 - r) * cell_l, x_lo = x_hi - cell_l;
      int col = 0;
      while (col < 3) {
        if ((glyph->rows[r] >> (2 - col) & 1) == 0) {
          ++col;
          continue;
        }
        int end = col;
        while (end < 3 && (glyph->rows[r] >> (2 - end) & 1) != 0) {
          ++end;
        }
        polygons.push_back(
            rectangle(x_lo, x_hi, glyph_left - end * cell_w, glyph_left - col * cell_w));
        col = end;
      }
    }
    ++k;
  }
  return polygons;
}

}  // namespace avm::sim
