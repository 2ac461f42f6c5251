// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The front-end's accuracy on simulated data (`avm-slam eval-perception`; docs/results.md): the
// configured segmenter on every sampled BEV frame three ways — on the BEV as the source gives it
// (with flares), after the configured flare remover, and on the source's flare-free truth BEV
// (the ceiling flare removal can reach) — and the flare remover's mask against the truth mask.
// Scores come from framework/eval (segmentation.h); the truth images are used only for scoring.
//
// With a stitcher configured and a source that streams camera sets, the stitched BEV of every
// sampled frame is also aligned tile by tile against the source's BEV of the same stamp
// (eval/bev_alignment.h): the share of textured 64 x 64 tiles within 5 m whose best shift is
// <= 2 px. The stitcher uses the evaluation's rig (the source's, with its calibration errors, or
// rig.file: the simulator's true rig is configs/rigs/sim_garage.yaml).
//
// The flare remover sees every BEV frame in order (it may use the frames before), the
// segmenter only the sampled ones. "Flare-heavy" frames are the sampled frames whose truth
// flare mask covers the largest share of the scored pixels (truth label ≠ 255): the top
// `flare_heavy_fraction` of them, at least one.
#ifndef AVM_FRAMEWORK_APP_PERCEPTION_EVALUATION_H_
#define AVM_FRAMEWORK_APP_PERCEPTION_EVALUATION_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "framework/config/config.h"
#include "framework/eval/bev_alignment.h"
#include "framework/eval/run_perception.h"
#include "framework/eval/segmentation.h"
#include "framework/plugin/plugin_registry.h"
#include "framework/rig/rig.h"

namespace avm::app {

struct PerceptionEvaluationOptions {
  int every_n = 10;                   // score BEV frames 0, n, 2n, ...
  int64_t max_frames = 0;             // BEV frames read from the source; 0 = all
  double flare_heavy_fraction = 0.5;  // (0, 1]: the share of sampled frames kept as flare-heavy
  int threads = 1;                    // the thread budget of each plugin instance
};

// One way of feeding the segmenter, over the chosen frames.
struct VariantScore {
  std::string name;  // "flared", "flare_removed", "flare_free"
  eval::SegmentationMetrics metrics;
};

struct PerceptionEvaluation {
  int64_t bev_frames = 0;                 // read from the source
  int sampled_frames = 0;                 // scored frames (with truth)
  int flare_heavy_frames = 0;             // of those, the flare-heavy ones
  double mean_flare_fraction_heavy = 0;   // their mean truth flare coverage
  std::vector<VariantScore> all_frames;   // flared, flare_removed (with a remover), flare_free
  std::vector<VariantScore> flare_heavy;  // the same over the flare-heavy frames
  double flare_mask_iou = 0.0;            // NaN without a flare remover; over flare-heavy frames
  double flare_mask_iou_all = 0.0;        // over every sampled frame
  // Of the mIoU gap between flared and flare-free input on flare-heavy frames, the share the
  // flare remover closes: (removed - flared) / (free - flared); NaN without a gap or remover.
  double gap_closed = 0.0;
  bool stitched = false;                 // a stitcher ran on the sampled camera sets
  eval::TileAlignment stitch_alignment;  // its tiles over every sampled frame
  double flare_removal_ms = 0.0;         // mean per frame [ms] (wall clock; not deterministic)
  double segmentation_ms = 0.0;
};

// Runs the configuration's source (it must stream BEV and truth images) and frontend slots.
// Throws sdk::Error / std::invalid_argument with the reason (no segmenter, no truth images).
PerceptionEvaluation evaluate_perception(const plugin::PluginRegistry& registry,
                                         const config::Config& config, const rig::Rig& rig,
                                         const PerceptionEvaluationOptions& options);

nlohmann::json to_json(const PerceptionEvaluation& evaluation);

}  // namespace avm::app

#endif  // AVM_FRAMEWORK_APP_PERCEPTION_EVALUATION_H_
