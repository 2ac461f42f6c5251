// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/loops/core/loop_detector_plugin.h"

#include <string>

#include "plugins/matchers/core/icp_options.h"

namespace avm::loops {
namespace {

using sdk::ParamSpec;

const char* plugin_name(LoopVariant variant) {
  return variant == LoopVariant::kSpq ? "spq" : "ordinary";
}

std::vector<double> class_weight_rows(const std::array<double, 256>& weights) {
  std::vector<double> rows;
  for (size_t c = 1; c < 255; ++c) {
    if (weights[c] != 0.0) {
      rows.push_back(static_cast<double>(c));
      rows.push_back(weights[c]);
    }
  }
  return rows;
}

}  // namespace

sdk::PluginInfo loop_plugin_info(LoopVariant variant) {
  const LoopOptions d;
  sdk::PluginInfo info{
      plugin_name(variant),
      "0.1.0",
      variant == LoopVariant::kSpq
          ? "loop detection with semantic pre-qualification (AVM-SLAM Algorithm 1): only "
            "keyframes and submaps whose rare marking classes reach a pre-score are matched"
          : "loop detection against nearby submaps: coarse correlative search, matcher "
            "refinement, match-score threshold (the paper's sim. AVP-SLAM)",
      {ParamSpec::Double("search_radius_m", d.search_radius_m, "m",
                         "candidate submaps: centre within this of the keyframe's estimate")
           .range(0.1, 1000.0),
       ParamSpec::Int("exclude_recent_submaps", d.exclude_recent_submaps, "",
                      "the newest finished submaps that are never loop candidates")
           .range(0, 1000),
       ParamSpec::Int("max_candidates", d.max_candidates, "",
                      "submaps matched per keyframe at most, nearest first")
           .range(1, 100),
       ParamSpec::Double("search_window_m", d.search_window_m, "m",
                         "coarse search half-width in x and y around the guess")
           .range(0.0, 50.0),
       ParamSpec::Double("search_window_deg", d.search_window_rad / kDegree, "deg",
                         "coarse search half-width in yaw around the guess")
           .range(0.0, 180.0),
       ParamSpec::Double("coarse_resolution_m", d.coarse_resolution_m, "m",
                         "cell of the coarse search's likelihood grids")
           .range(0.02, 1.0),
       ParamSpec::Double("coarse_sigma_m", d.coarse_sigma_m, "m",
                         "sigma of the likelihood grids' Gaussian around each submap point")
           .range(0.02, 2.0),
       ParamSpec::Double("min_coarse_score", d.min_coarse_score, "",
                         "candidates whose best coarse score is lower are not matched")
           .range(0.0, 1.0),
       ParamSpec::Double("max_ambiguity", d.max_ambiguity, "",
                         "reject when a coarse pose beyond ambiguity_radius_m of the best "
                         "scores this fraction of it (a repeated place); 1 = off")
           .range(0.01, 1.0),
       ParamSpec::Double("ambiguity_radius_m", d.ambiguity_radius_m, "m",
                         "coarse poses nearer than this to the best are the same peak")
           .range(0.05, 50.0),
       ParamSpec::Double("min_score", d.min_score, "",
                         "a converged, non-degenerate match is a loop at this match score")
           .range(0.0, 1.0),
       ParamSpec::Int("min_overlap_points", d.min_overlap_points, "",
                      "a loop's match needs this many submap points under the query's "
                      "footprint; 0 = off")
           .range(0, 1000000000),
       ParamSpec::Bool("consistency_check", d.consistency_check,
                       "keep an accepted loop only if it agrees with the last kept one"),
       ParamSpec::Double("consistency_translation_m", d.consistency_translation_m, "m",
                         "consistency tolerance on the keyframe position the loops imply")
           .range(0.01, 100.0),
       ParamSpec::Double("consistency_rotation_deg", d.consistency_rotation_rad / kDegree, "deg",
                         "consistency tolerance on the keyframe yaw the loops imply")
           .range(0.01, 180.0),
       ParamSpec::Int("consistency_max_keyframe_gap", d.consistency_max_keyframe_gap, "",
                      "the last kept loop is compared only this many keyframe ids back")
           .range(1, 1000000000)}};
  if (variant == LoopVariant::kSpq) {
    info.params.push_back(ParamSpec::Array(
        "class_weights", -1, 2, class_weight_rows(d.class_weights), "",
        "SPQ rarity weights, rows (class_id 1..254, weight >= 0); absent classes 0"));
    info.params.push_back(
        ParamSpec::Int("min_class_points", d.min_class_points, "",
                       "a class is present in a keyframe or submap with this many points")
            .range(1, 1000000000));
    info.params.push_back(ParamSpec::Double("min_prescore", d.min_prescore, "",
                                            "keyframes and submaps below this pre-score do "
                                            "not take part")
                              .range(0.0, 1000.0));
  }
  return info;
}

LoopOptions loop_options_from(const sdk::Params& params, LoopVariant variant) {
  LoopOptions o;
  o.search_radius_m = params.get_double("search_radius_m");
  o.exclude_recent_submaps = static_cast<int>(params.get_int("exclude_recent_submaps"));
  o.max_candidates = static_cast<int>(params.get_int("max_candidates"));
  o.search_window_m = params.get_double("search_window_m");
  o.search_window_rad = params.get_double("search_window_deg") * kDegree;
  o.coarse_resolution_m = params.get_double("coarse_resolution_m");
  o.coarse_sigma_m = params.get_double("coarse_sigma_m");
  o.min_coarse_score = params.get_double("min_coarse_score");
  o.min_score = params.get_double("min_score");
  o.min_overlap_points = static_cast<int>(params.get_int("min_overlap_points"));
  o.max_ambiguity = params.get_double("max_ambiguity");
  o.ambiguity_radius_m = params.get_double("ambiguity_radius_m");
  o.consistency_check = params.get_bool("consistency_check");
  o.consistency_translation_m = params.get_double("consistency_translation_m");
  o.consistency_rotation_rad = params.get_double("consistency_rotation_deg") * kDegree;
  o.consistency_max_keyframe_gap = static_cast<int>(params.get_int("consistency_max_keyframe_gap"));
  std::vector<std::string> problems;
  o.prequalify = variant == LoopVariant::kSpq;
  if (o.prequalify) {
    matchers::class_weights_from_rows(params.get_array("class_weights"), &o.class_weights,
                                      &problems);
    o.min_class_points = static_cast<int>(params.get_int("min_class_points"));
    o.min_prescore = params.get_double("min_prescore");
  }
  if (problems.empty()) {
    problems = validate_loop_options(o);
  }
  if (!problems.empty()) {
    std::string message = std::string("loop detector '") + plugin_name(variant) + "': ";
    for (size_t i = 0; i < problems.size(); ++i) {
      message += (i ? "; " : "") + problems[i];
    }
    throw sdk::invalid_argument(message);
  }
  return o;
}

LoopDetectorPluginBody::LoopDetectorPluginBody(const sdk::PluginContext& context,
                                               LoopVariant variant)
    : LoopDetectorPlugin(context),
      detector_(loop_options_from(context.params(), variant),
                std::string("loop detector '") + plugin_name(variant) + "'") {}

void LoopDetectorPluginBody::set_matcher(sdk::Matcher matcher) { detector_.set_matcher(matcher); }

void LoopDetectorPluginBody::add_submap(int64_t submap_id, const avm_point_cloud_view& points,
                                        const avm_pose& T_map_submap) {
  detector_.add_submap(submap_id, points, T_map_submap);
}

void LoopDetectorPluginBody::update_poses(const int64_t* submap_ids, const avm_pose* T_map_submap,
                                          size_t count) {
  detector_.update_poses(submap_ids, T_map_submap, count);
}

std::vector<avm_loop_candidate> LoopDetectorPluginBody::detect(int64_t keyframe_id,
                                                               const avm_point_cloud_view& points,
                                                               const avm_pose& T_map_keyframe) {
  return detector_.detect(keyframe_id, points, T_map_keyframe);
}

}  // namespace avm::loops
