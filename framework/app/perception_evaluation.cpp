// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/app/perception_evaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <stdexcept>

#include "avm/sdk/sdk.h"
#include "framework/rig/sdk_rig.h"

namespace avm::app {
namespace {

using Clock = std::chrono::steady_clock;

enum Variant { kFlared = 0, kRemoved = 1, kFree = 2 };
constexpr const char* kVariantNames[] = {"flared", "flare_removed", "flare_free"};

struct FrameScore {
  double flare_fraction = 0.0;
  std::vector<eval::ConfusionMatrix> confusion;  // per variant
  eval::MaskIou flare;
};

struct PendingFrame {
  int64_t stamp_ns = -1;
  sdk::Image bev;
  sdk::Image removed;
  sdk::Image mask;
  bool has_mask = false;
};

eval::LabelImageView label_view(const avm_image_view& v) {
  return eval::LabelImageView{v.data, v.width, v.height, static_cast<size_t>(v.stride_bytes)};
}

void merge(const eval::ConfusionMatrix& from, eval::ConfusionMatrix* into) {
  const int n = from.num_classes();
  for (int t = 0; t < n; ++t) {
    for (int p = 0; p < n; ++p) {
      if (const uint64_t c = from.count(t, p)) into->add(t, p, c);
    }
    if (const uint64_t c = from.invalid_predictions(t)) into->add(t, 255, c);
  }
}

// The share of scored pixels (truth label ≠ 255) the truth flare mask covers.
double flare_fraction(const avm_image_view& labels, const avm_image_view& mask) {
  uint64_t scored = 0, flared = 0;
  for (int32_t r = 0; r < labels.height; ++r) {
    const uint8_t* l = labels.data + static_cast<size_t>(r) * labels.stride_bytes;
    const uint8_t* m = mask.data + static_cast<size_t>(r) * mask.stride_bytes;
    for (int32_t c = 0; c < labels.width; ++c) {
      if (l[c] != 255) {
        ++scored;
        flared += m[c] == 255 ? 1 : 0;
      }
    }
  }
  return scored == 0 ? 0.0 : static_cast<double>(flared) / static_cast<double>(scored);
}

double miou(const eval::SegmentationMetrics& m) { return m.mean_marking_iou; }

}  // namespace

PerceptionEvaluation evaluate_perception(const plugin::PluginRegistry& registry,
                                         const config::Config& config, const rig::Rig& rig,
                                         const PerceptionEvaluationOptions& options) {
  if (!config.frontend.segmenter.enabled()) {
    throw std::invalid_argument("frontend.segmenter.plugin is empty: nothing to evaluate");
  }
  if (options.every_n < 1 || !(options.flare_heavy_fraction > 0.0) ||
      options.flare_heavy_fraction > 1.0) {
    throw std::invalid_argument("--every must be >= 1 and --flare-heavy in (0, 1]");
  }
  plugin::InstanceOptions base;
  base.thread_budget = options.threads;
  base.rig = std::make_shared<const sdk::Rig>(rig::to_sdk_rig(rig));
  auto make = [&](avm_family family, const config::PluginSlot& slot, const char* name) {
    plugin::InstanceOptions o = base;
    o.instance_name = name;
    return registry.create(family, slot.plugin, slot.params, o);
  };
  plugin::InstanceOptions source_options = base;
  source_options.instance_name = "source";
  source_options.rig = nullptr;
  const plugin::PluginInstance source_instance = registry.create(
      AVM_FAMILY_SOURCE, config.source.plugin, config.source.params, source_options);
  const auto source = source_instance.client<sdk::Source, avm_source_table>();
  const uint32_t needed = AVM_SENSOR_BEV | AVM_SENSOR_TRUTH_IMAGES;
  if ((source.provided_sensors() & needed) != needed) {
    throw std::invalid_argument("source '" + config.source.plugin +
                                "' must stream bev and truth_images (e.g. source.params.streams)");
  }
  const plugin::PluginInstance segmenter_instance =
      make(AVM_FAMILY_SEGMENTER, config.frontend.segmenter, "frontend.segmenter");
  const auto segmenter = segmenter_instance.client<sdk::Segmenter, avm_segmenter_table>();
  std::optional<plugin::PluginInstance> remover_instance;
  if (config.frontend.flare_remover.enabled()) {
    remover_instance =
        make(AVM_FAMILY_FLARE_REMOVER, config.frontend.flare_remover, "frontend.flare_remover");
  }
  std::optional<plugin::PluginInstance> stitcher_instance;
  if (config.frontend.stitcher.enabled() && (source.provided_sensors() & AVM_SENSOR_CAMERAS)) {
    stitcher_instance = make(AVM_FAMILY_STITCHER, config.frontend.stitcher, "frontend.stitcher");
  }
  cv::Mat stitched;
  int64_t stitched_ns = -1;
  const int variants = remover_instance ? 3 : 2;
  auto variant_index = [&](Variant v) { return remover_instance || v == kFlared ? v : v - 1; };

  eval::SegmentationOptions seg_options;
  for (const config::SemanticClass& k : config.classes) {
    seg_options.num_classes = std::max(seg_options.num_classes, k.id + 1);
  }
  PerceptionEvaluation out;
  std::vector<FrameScore> frames;
  PendingFrame pending;
  double remove_s = 0.0, segment_s = 0.0;
  int64_t removed_frames = 0, segmented = 0;
  avm_source_event event{};
  while (source.next(&event)) {
    if (event.kind == AVM_SENSOR_CAMERAS && stitcher_instance &&
        out.bev_frames % options.every_n == 0) {
      const avm_image_view bev =
          stitcher_instance->client<sdk::Stitcher, avm_stitcher_table>().stitch(event.images,
                                                                                event.image_count);
      cv::Mat(bev.height, bev.width, CV_8UC3, const_cast<uint8_t*>(bev.data),
              static_cast<size_t>(bev.stride_bytes))
          .copyTo(stitched);
      stitched_ns = event.stamp_ns;
    }
    if (event.kind == AVM_SENSOR_BEV) {
      if (options.max_frames > 0 && out.bev_frames == options.max_frames) {
        break;
      }
      const bool sampled = out.bev_frames % options.every_n == 0;
      ++out.bev_frames;
      const avm_image_view& bev = event.images[0];
      if (sampled && stitched_ns == event.stamp_ns) {
        const cv::Mat reference(bev.height, bev.width, CV_8UC3, const_cast<uint8_t*>(bev.data),
                                static_cast<size_t>(bev.stride_bytes));
        if (reference.size() != stitched.size()) {
          throw std::invalid_argument("the stitcher's BEV differs in size from the source's");
        }
        out.stitch_alignment.append(eval::align_tiles(stitched, eval::nonblack(stitched), reference,
                                                      eval::nonblack(reference), base.rig->bev));
        out.stitched = true;
      }
      if (sampled) {
        pending.stamp_ns = event.stamp_ns;
        pending.bev.assign(bev);
      }
      if (remover_instance) {
        const auto start = Clock::now();
        const sdk::FlareRemoval r =
            remover_instance->client<sdk::FlareRemover, avm_flare_remover_table>().remove(bev);
        remove_s += std::chrono::duration<double>(Clock::now() - start).count();
        ++removed_frames;
        if (sampled) {
          pending.removed.assign(r.bev);
          pending.has_mask = r.mask.data != nullptr;
          if (pending.has_mask) pending.mask.assign(r.mask);
        }
      }
    } else if (event.kind == AVM_SENSOR_TRUTH_IMAGES && event.stamp_ns == pending.stamp_ns) {
      const avm_image_view& truth_labels = event.images[AVM_TRUTH_LABELS];
      const avm_image_view& truth_mask = event.images[AVM_TRUTH_FLARE_MASK];
      FrameScore score;
      score.flare_fraction = flare_fraction(truth_labels, truth_mask);
      score.confusion.assign(variants, eval::ConfusionMatrix(seg_options));
      auto segment = [&](const avm_image_view& image, Variant v) {
        const auto start = Clock::now();
        const avm_image_view labels = segmenter.segment(image);
        segment_s += std::chrono::duration<double>(Clock::now() - start).count();
        ++segmented;
        score.confusion[variant_index(v)].accumulate(label_view(truth_labels), label_view(labels));
      };
      segment(pending.bev.view(), kFlared);
      if (remover_instance) {
        segment(pending.removed.view(), kRemoved);
        if (pending.has_mask) {
          const eval::LabelImageView ignore = label_view(truth_labels);
          score.flare.accumulate(label_view(truth_mask), label_view(pending.mask.view()), &ignore);
        }
      }
      segment(event.images[AVM_TRUTH_FLARE_FREE_BEV], kFree);
      frames.push_back(std::move(score));
      pending.stamp_ns = -1;
    }
  }
  if (frames.empty()) {
    throw std::invalid_argument("no sampled BEV frame had truth images");
  }
  out.sampled_frames = static_cast<int>(frames.size());
  std::vector<size_t> order(frames.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return frames[a].flare_fraction > frames[b].flare_fraction;
  });
  const size_t heavy = std::max<size_t>(
      1, static_cast<size_t>(std::ceil(options.flare_heavy_fraction * frames.size() - 1e-9)));
  out.flare_heavy_frames = static_cast<int>(heavy);

  std::vector<eval::ConfusionMatrix> all(variants, eval::ConfusionMatrix(seg_options));
  std::vector<eval::ConfusionMatrix> top(variants, eval::ConfusionMatrix(seg_options));
  uint64_t flare_i = 0, flare_u = 0, flare_i_all = 0, flare_u_all = 0;
  for (size_t rank = 0; rank < order.size(); ++rank) {
    const FrameScore& f = frames[order[rank]];
    for (int v = 0; v < variants; ++v) {
      merge(f.confusion[v], &all[v]);
      if (rank < heavy) merge(f.confusion[v], &top[v]);
    }
    flare_i_all += f.flare.intersection();
    flare_u_all += f.flare.union_count();
    if (rank < heavy) {
      flare_i += f.flare.intersection();
      flare_u += f.flare.union_count();
      out.mean_flare_fraction_heavy += f.flare_fraction / static_cast<double>(heavy);
    }
  }
  for (int v = 0; v < 3; ++v) {
    if (v == kRemoved && !remover_instance) continue;
    const int i = variant_index(static_cast<Variant>(v));
    out.all_frames.push_back({kVariantNames[v], eval::compute_segmentation_metrics(all[i])});
    out.flare_heavy.push_back({kVariantNames[v], eval::compute_segmentation_metrics(top[i])});
  }
  const double nan = std::nan("");
  out.flare_mask_iou = flare_u > 0 ? static_cast<double>(flare_i) / flare_u : nan;
  out.flare_mask_iou_all = flare_u_all > 0 ? static_cast<double>(flare_i_all) / flare_u_all : nan;
  out.gap_closed = nan;
  if (remover_instance) {
    const double flared = miou(out.flare_heavy[0].metrics);
    const double removed = miou(out.flare_heavy[1].metrics);
    const double free = miou(out.flare_heavy[2].metrics);
    if (free - flared > 1e-9) out.gap_closed = (removed - flared) / (free - flared);
  }
  out.flare_removal_ms = removed_frames > 0 ? 1e3 * remove_s / removed_frames : 0.0;
  out.segmentation_ms = segmented > 0 ? 1e3 * segment_s / segmented : 0.0;
  return out;
}

nlohmann::json to_json(const PerceptionEvaluation& e) {
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  auto scores = [&](const std::vector<VariantScore>& list) {
    nlohmann::json j = nlohmann::json::object();
    for (const VariantScore& s : list) {
      nlohmann::json iou = nlohmann::json::array();
      for (double v : s.metrics.iou) iou.push_back(number(v));
      j[s.name] = {{"miou", number(s.metrics.mean_marking_iou)},
                   {"iou", iou},
                   {"pixel_accuracy", number(s.metrics.pixel_accuracy)},
                   {"counted_pixels", s.metrics.counted_pixels}};
    }
    return j;
  };
  return {
      {"bev_frames", e.bev_frames},
      {"sampled_frames", e.sampled_frames},
      {"flare_heavy_frames", e.flare_heavy_frames},
      {"mean_flare_fraction_heavy", e.mean_flare_fraction_heavy},
      {"all_frames", scores(e.all_frames)},
      {"flare_heavy", scores(e.flare_heavy)},
      {"flare_mask_iou", number(e.flare_mask_iou)},
      {"flare_mask_iou_all", number(e.flare_mask_iou_all)},
      {"gap_closed", number(e.gap_closed)},
      {"stitch_alignment",
       e.stitched ? nlohmann::json{{"tiles", e.stitch_alignment.tiles()},
                                   {"fraction_within_2px", e.stitch_alignment.fraction_within(2.0)},
                                   {"median_px", e.stitch_alignment.quantile(0.5)},
                                   {"p95_px", e.stitch_alignment.quantile(0.95)}}
                  : nlohmann::json()},
      {"timing_ms", {{"flare_removal", e.flare_removal_ms}, {"segmentation", e.segmentation_ms}}}};
}

}  // namespace avm::app
