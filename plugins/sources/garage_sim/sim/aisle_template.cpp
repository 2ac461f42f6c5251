// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/aisle_template.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "plugins/sources/garage_sim/sim/text_glyphs.h"

namespace avm::sim {
namespace {

// Draw indices (the `index` of CounterRng::bits) of the template's properties.
enum Draw : uint64_t {
  kAngle = 0,
  kLineWidth,
  kClosed,
  kCentre,
  kCentreColor,
  kEdgeLines,
  kZebraStart,
  kZebraEnd,
  kStopWidth,
  kArrowCount,
  kTextCount,
  kArrowLength,
  kItemBase = 100,  // + 8·item: its kind, shape, direction, jitter, text
};

constexpr double kItemLaneOffset = 1.45;  // [m] |l| of a lane's items in two-way aisles
constexpr double kItemClearEnds = 6.5;    // [m] items stay this far from the aisle's ends
constexpr std::array<const char*, 3> kTexts = {"SLOW", "EXIT", "P"};

}  // namespace

AisleTemplate make_aisle_template(int template_id, bool angled, const AisleGeometry& geometry,
                                  const CounterRng& layout_rng) {
  const auto t = static_cast<uint64_t>(template_id);
  auto u = [&](uint64_t draw) { return layout_rng.uniform(t, draw); };
  AisleTemplate tpl;
  tpl.id = template_id;
  tpl.slot_angle = !angled ? M_PI / 2 : (u(kAngle) < 0.6 ? M_PI / 3 : M_PI / 4);
  tpl.slot_line_width = 0.01 * std::round(10.0 + 10.0 * u(kLineWidth));
  tpl.closed_slots = u(kClosed) < 0.5;
  tpl.one_way = angled;
  if (tpl.one_way) {
    tpl.centre = CentreLine::kNone;
  } else {
    const double c = u(kCentre);
    tpl.centre = c < 0.5 ? CentreLine::kDashed : (c < 0.8 ? CentreLine::kSolid : CentreLine::kNone);
  }
  tpl.centre_color = u(kCentreColor) < 0.5 ? PaintColor::kYellow : PaintColor::kWhite;
  tpl.edge_lines = !tpl.closed_slots && u(kEdgeLines) < 0.5;
  tpl.zebra_start = u(kZebraStart) < 0.5;
  tpl.zebra_end = u(kZebraEnd) < 0.6;
  tpl.stop_line_width = 0.3 + 0.1 * u(kStopWidth);

  const int n_arrows = 2 + static_cast<int>(3.0 * u(kArrowCount));
  const int n_texts = static_cast<int>(2.0 * u(kTextCount));
  const double arrow_length = 4.5 + 1.0 * u(kArrowLength);
  const double span = geometry.length - 2.0 * kItemClearEnds;
  const int n_items = std::max(0, std::min(n_arrows + n_texts, static_cast<int>(span / 7.0)));
  const double pitch = n_items > 0 ? span / n_items : 0.0;
  for (int i = 0; i < n_items; ++i) {
    const uint64_t base = kItemBase + 8 * static_cast<uint64_t>(i);
    AisleItem item;
    // Texts are interleaved at random among the arrows; the first n_texts draws win.
    item.is_text = u(base) < static_cast<double>(n_texts) / (n_arrows + n_texts);
    item.shape = static_cast<ArrowShape>(
        std::min(kArrowShapeCount - 1, static_cast<int>(kArrowShapeCount * u(base + 1))));
    item.forward = tpl.one_way || u(base + 2) < 0.5;
    const double jitter = std::min(1.0, 0.5 * (pitch - 6.0));
    item.s = kItemClearEnds + (i + 0.5) * pitch + jitter * (2.0 * u(base + 3) - 1.0);
    item.l = tpl.one_way ? 0.0 : (item.forward ? -kItemLaneOffset : kItemLaneOffset);
    if (item.is_text) {
      item.text = kTexts[std::min<size_t>(kTexts.size() - 1,
                                          static_cast<size_t>(kTexts.size() * u(base + 4)))];
      item.size = item.text.size() == 1 ? 3.0 : 1.8;
    } else {
      item.size = arrow_length;
    }
    tpl.items.push_back(item);
  }
  return tpl;
}

}  // namespace avm::sim
