// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/eval/run_evaluation.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "framework/io/map_file.h"

namespace avm::eval {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// NaN and infinities have no JSON form: null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json statistics_json(const ErrorStatistics& s) {
  return {{"count", s.count},         {"rmse_m", number(s.rmse)}, {"mean_m", number(s.mean)},
          {"median_m", number(s.median)}, {"max_m", number(s.max)}};
}

json ate_json(const AteResult& a) {
  json j = statistics_json(a.translation_m);
  j["matched"] = a.matched;
  j["degenerate_alignment"] = a.alignment.degenerate;
  if (a.alignment.degenerate) j["degenerate_reason"] = a.alignment.degenerate_reason;
  return j;
}

json accuracy_json(const RunAccuracy& a, const std::string& file) {
  json j = {{"file", file}};
  if (a.not_evaluated) {
    j["not_evaluated"] = *a.not_evaluated;
    return j;
  }
  j["ate_se2"] = ate_json(a.ate_se2);
  j["ate_se3"] = ate_json(a.ate_se3);
  j["drift"] = {{"path_length_m", number(a.drift.path_length_m)},
                {"endpoint_error_m", number(a.drift.endpoint_translation_error_m)},
                {"endpoint_rotation_deg", number(a.drift.endpoint_rotation_error_deg)},
                {"percent", number(a.drift.drift_percent)}};
  json rpe = json::array();
  for (const RpeSegmentResult& r : a.rpe.segments) {
    rpe.push_back({{"segment_m", r.segment_length_m},
                   {"segments", r.segment_count},
                   {"translation_rmse_m", number(r.translation_rmse_m)},
                   {"translation_rmse_percent", number(r.translation_rmse_percent)},
                   {"translation_max_m", number(r.translation_max_m)},
                   {"rotation_rmse_deg", number(r.rotation_rmse_deg)},
                   {"rotation_max_deg", number(r.rotation_max_deg)}});
  }
  j["rpe"] = rpe;
  return j;
}

json perception_json(const RunPerception& p) {
  if (p.not_evaluated) return {{"not_evaluated", *p.not_evaluated}};
  json iou = json::object();
  for (size_t c = 0; c < p.segmentation.iou.size(); ++c) {
    if (p.segmentation.present[c]) iou[short_class_name(static_cast<int>(c))] = number(p.segmentation.iou[c]);
  }
  json j = {{"frames", p.frames},
            {"miou", number(p.segmentation.mean_marking_iou)},
            {"iou_by_class", iou},
            {"pixel_accuracy", number(p.segmentation.pixel_accuracy)}};
  if (p.flare_mask_iou) j["flare_mask_iou"] = number(*p.flare_mask_iou);
  return j;
}

json loops_json(const RunLoopEvaluation& l) {
  return {{"candidates", l.candidates},
          {"accepted", l.truth.accepted},
          {"true_accepted", l.truth.true_accepted},
          {"true_rejected", l.truth.true_rejected},
          {"origin_true_accepted", l.truth.origin_true_accepted},
          {"precision", number(l.truth.precision)},
          {"recall", number(l.truth.recall)},
          {"opportunities", l.truth.opportunities},
          {"recalled_keyframes", l.truth.recalled_keyframes}};
}

json pair_errors_json(const PairErrors& e) {
  return {{"pairs", e.pairs},
          {"mae_m", number(e.mae)},
          {"rmse_m", number(e.rmse)},
          {"max_m", number(e.max)}};
}

json xy(const Eigen::Vector2d& p) { return json::array({p.x(), p.y()}); }

json surveyed_json(const MapAccuracy& a) {
  json points = json::array();
  for (const SurveyedPointResult& r : a.points) {
    json p = {{"name", r.point.name},   {"class_id", r.point.class_id}, {"type", r.point.type},
              {"world", xy(r.point.world)}, {"observed", r.observed}, {"found", r.found}};
    if (r.observed) {
      p["keyframe_id"] = r.keyframe_id;
      p["predicted"] = xy(r.predicted);
    }
    if (r.found) p["measured"] = xy(r.measured);
    if (!r.why_not_found.empty()) p["why_not_found"] = r.why_not_found;
    points.push_back(p);
  }
  return {{"map", pair_errors_json(a.map)},
          {"pose_only", pair_errors_json(a.pose_only)},
          {"not_observed", a.not_observed},
          {"not_found", a.not_found},
          {"points", points}};
}

json dense_class_json(const DenseClassAccuracy& c) {
  return {{"class_id", c.class_id},
          {"name", c.name},
          {"map_points", c.map_points},
          {"map_points_within", c.map_points_within},
          {"samples", c.samples},
          {"samples_within", c.samples_within},
          {"samples_not_observed", c.samples_not_observed},
          {"precision", number(c.precision)},
          {"recall", number(c.recall)},
          {"chamfer_m", number(c.chamfer_m)},
          {"map_to_truth_m", number(c.map_to_truth_m)},
          {"truth_to_map_m", number(c.truth_to_map_m)}};
}

json dense_json(const DenseMapAccuracy& d) {
  json classes = json::array();
  for (const DenseClassAccuracy& c : d.classes) classes.push_back(dense_class_json(c));
  return {{"tolerance_m", d.options.tolerance_m},
          {"sample_spacing_m", d.options.sample_spacing_m},
          {"chamfer_truncation_m", d.options.chamfer_truncation_m},
          {"overall", dense_class_json(d.overall)},
          {"classes", classes}};
}

std::vector<StageRate> read_stage_rates(const fs::path& timing_file) {
  std::vector<StageRate> rates;
  if (!fs::exists(timing_file)) return rates;
  std::ifstream in(timing_file);
  json timing;
  try {
    in >> timing;
  } catch (const json::exception& e) {
    throw std::runtime_error(timing_file.string() + ": not JSON: " + e.what());
  }
  const auto add = [&](const std::string& name, const json& t) {
    if (!t.is_object() || !t.contains("frames") || !t["frames"].is_number()) return;
    StageRate r;
    r.stage = name;
    r.frames = t["frames"].get<int64_t>();
    if (r.frames == 0) return;
    r.median_ms = t.value("median_ms", 0.0);
    r.p90_ms = t.value("p90_ms", 0.0);
    r.max_ms = t.value("max_ms", 0.0);
    r.median_fps = t.value("median_fps", 0.0);
    r.total_s = t.value("total_s", 0.0);
    rates.push_back(r);
  };
  if (timing.contains("perception") && timing["perception"].is_object()) {
    for (const char* stage : {"stitch", "flare_removal", "segmentation", "extraction", "chain"}) {
      if (timing["perception"].contains(stage)) {
        add(std::string("perception.") + stage, timing["perception"][stage]);
      }
    }
  }
  for (const char* stage : {"tracking", "frontend", "mapping"}) {
    if (timing.contains(stage)) add(stage, timing[stage]);
  }
  return rates;
}

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "n/a";
  char text[48];
  std::snprintf(text, sizeof(text), "%.*f", decimals, v);
  return text;
}

std::string trajectory_line(const std::string& what, const RunAccuracy& a) {
  std::string line = "trajectory (" + what + "): " + to_string(a);
  if (!a.not_evaluated) {
    line += "; ATE (SE(3)-aligned) RMSE " + fixed(a.ate_se3.translation_m.rmse, 3) + " m";
  }
  return line;
}

}  // namespace

RunEvaluation evaluate_run(const RunFiles& files, const RunEvaluationOptions& options) {
  if (!fs::is_directory(files.run)) {
    throw std::runtime_error(files.run.string() + ": not a run directory");
  }
  const fs::path truth_trajectory = files.truth / "trajectory.tum";
  if (!fs::exists(truth_trajectory)) {
    throw std::runtime_error(truth_trajectory.string() +
                             ": no ground-truth trajectory (give the truth with --truth DIR)");
  }
  RunEvaluation e{files, {}, {}, {}, {}, {}, {}, {}, {}};
  e.tracked = evaluate_run_accuracy(files, "trajectory.tum");
  const bool mapped = fs::exists(files.run / "map.avmmap");
  if (fs::exists(files.run / "trajectory_map.tum")) {
    e.map = evaluate_run_accuracy(files, "trajectory_map.tum");
  } else {
    e.not_evaluated.push_back("trajectory (map): no trajectory_map.tum (the back-end did not run)");
  }
  if (fs::is_directory(files.run / "labels")) {
    e.perception = evaluate_run_perception(files, options.segmentation);
  } else {
    e.not_evaluated.push_back("segmentation: no labels/ (no label images were sampled)");
  }
  if (mapped && fs::exists(files.run / "loops.csv")) {
    e.loops = evaluate_run_loops(files);
  } else {
    e.not_evaluated.push_back("loops: no loops.csv and map.avmmap (no loop detector ran)");
  }
  if (!mapped) {
    e.not_evaluated.push_back("map: no map.avmmap (the back-end did not run)");
  } else if (!options.bev) {
    e.not_evaluated.push_back("map: no BEV footprint (no rig.yaml in the run directory)");
  } else {
    if (fs::exists(files.truth / "surveyed_points.csv")) {
      e.surveyed = evaluate_run_map_accuracy(files, *options.bev, options.surveyed);
    } else {
      e.not_evaluated.push_back("surveyed points: no surveyed_points.csv in the truth");
    }
    if (fs::exists(files.truth / "vector_map.json") && e.map && !e.map->not_evaluated) {
      e.dense = evaluate_run_dense_map_accuracy(files, e.map->ate_se2.alignment.T_world_ref, *options.bev,
                                                options.dense);
    } else {
      e.not_evaluated.push_back("dense map: needs vector_map.json in the truth and an aligned "
                                "trajectory_map.tum");
    }
  }
  e.stages = read_stage_rates(files.run / "timing.json");
  return e;
}

json to_json(const RunEvaluation& e) {
  json j = {{"format", "avm-slam-eval"},
            {"version", 1},
            {"run_dir", fs::absolute(e.files.run).string()},
            {"truth_dir", fs::absolute(e.files.truth).string()}};
  j["trajectory"]["tracked"] = accuracy_json(e.tracked, "trajectory.tum");
  if (e.map) j["trajectory"]["map"] = accuracy_json(*e.map, "trajectory_map.tum");
  if (e.perception) j["segmentation"] = perception_json(*e.perception);
  if (e.loops) j["loops"] = loops_json(*e.loops);
  if (e.surveyed) j["surveyed_points"] = surveyed_json(*e.surveyed);
  if (e.dense) j["dense_map"] = dense_json(*e.dense);
  json stages = json::object();
  for (const StageRate& r : e.stages) {
    stages[r.stage] = {{"frames", r.frames},           {"median_ms", number(r.median_ms)},
                       {"p90_ms", number(r.p90_ms)},   {"max_ms", number(r.max_ms)},
                       {"median_fps", number(r.median_fps)}, {"total_s", number(r.total_s)}};
  }
  j["stages"] = stages;
  j["not_evaluated"] = e.not_evaluated;
  return j;
}

std::vector<std::string> summary_lines(const RunEvaluation& e) {
  std::vector<std::string> lines;
  lines.push_back(trajectory_line("tracked", e.tracked));
  if (e.map) lines.push_back(trajectory_line("map", *e.map));
  if (e.perception) lines.push_back(to_string(*e.perception));
  if (e.loops) lines.push_back("loops: " + to_string(*e.loops));
  if (e.surveyed) lines.push_back("map (surveyed points, Table II): " + to_string(*e.surveyed));
  if (e.dense) lines.push_back("map (dense, vs marking map): " + to_string(*e.dense));
  if (!e.stages.empty()) {
    std::string s = "frames per second (median):";
    for (const StageRate& r : e.stages) s += " " + r.stage + " " + fixed(r.median_fps, 1) + ",";
    s.pop_back();
    lines.push_back(s);
  }
  for (const std::string& n : e.not_evaluated) lines.push_back("not evaluated: " + n);
  return lines;
}

}  // namespace avm::eval
