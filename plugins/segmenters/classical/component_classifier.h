// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The class of each paint component, from its shape features (component_features.h) and its
// neighbours, by rules whose thresholds are ClassicalOptions fields (chosen on the training
// seeds 3 and 4 of tests/data/sim/sim_small.yaml). The garage's markings (docs/simulator.md):
//   lane line      thin (0.15 m), straight, 3 m dashes or long solid lines along the aisle
//   slot line      thin (0.10–0.20 m); a comb (back or entry line with its separators), a
//                  line across the aisle, or a line with a parallel neighbour at the slot
//                  pitch (2.5–3.5 m)
//   zebra          wide stripes (0.45 × 3 m) side by side at a 0.9 m pitch
//   arrow          4.5–5.5 m long, a 0.3 m shaft under a 0.9 m head: thick part on a thin
//                  stroke; or a lone 0.3 m line along the aisle (a shaft whose head is hidden)
//   other paint    a lone wide stripe (stop line: 0.3–0.4 m × half the aisle); glyphs: a
//                  glyph-sized component beside another (SLOW, EXIT) or a lone 3 m "P"
// The aisle's axis is that of the longest line longer than any separator, else the vehicle's
// (the BEV's v axis). Components too small, too thick (they hold a disc wider than
// max_stroke_width_m: flares, lit patches), too faint (seed_ratio) or with soft edges
// (min_edge_sharpness: flares) are background.
// Stateless apart from reused scratch; not thread-safe.
#ifndef AVM_PLUGINS_SEGMENTERS_CLASSICAL_COMPONENT_CLASSIFIER_H_
#define AVM_PLUGINS_SEGMENTERS_CLASSICAL_COMPONENT_CLASSIFIER_H_

#include <cstdint>
#include <vector>

#include "plugins/segmenters/classical/classical_options.h"
#include "plugins/segmenters/classical/component_features.h"

namespace avm::seg {

// Shape category of a component before its neighbours are looked at.
enum class Shape : uint8_t { kNone, kArrow, kComb, kLine, kStripe, kCompact };

class ComponentClassifier {
 public:
  explicit ComponentClassifier(const ClassicalOptions& options) : options_(options) {}

  // classes[i] = class id of component i (entry 0 = background); `features` indexed by label.
  void classify(const std::vector<ComponentFeatures>& features, std::vector<uint8_t>* classes);

  // The shape category of one component (no context); exposed for tests and tuning.
  Shape shape_of(const ComponentFeatures& f) const;

 private:
  // True when b lies beside a (parallel, lateral offset in [lo, hi] m, overlapping along a).
  bool beside(const ComponentFeatures& a, const ComponentFeatures& b, double lo, double hi) const;

  ClassicalOptions options_;
  std::vector<Shape> shapes_;
};

}  // namespace avm::seg

#endif  // AVM_PLUGINS_SEGMENTERS_CLASSICAL_COMPONENT_CLASSIFIER_H_
