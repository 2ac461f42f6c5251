// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/config/config_loader.h"

#include <filesystem>
#include <stdexcept>
#include <utility>

#include "framework/config/config_schema.h"
#include "framework/config/dds_names.h"
#include "framework/config/document_emitter.h"
#include "framework/config/effective_access.h"
#include "framework/config/override.h"
#include "framework/config/source_file.h"
#include "framework/config/validator.h"

namespace avm::config {
namespace {

std::string display_name(const std::string& path) {
  return path.empty() ? std::string(kBuiltinDefaultConfig) : path;
}

std::string working_dir() {
  std::error_code ec;
  const auto cwd = std::filesystem::current_path(ec);
  return ec ? std::string(".") : cwd.generic_string();
}

DocNode with_overrides(const std::string& text, const std::string& file,
                       const std::vector<std::string>& overrides, std::vector<Problem>* problems) {
  DocNode root = parse_document(text, file);
  for (size_t i = 0; i < overrides.size(); ++i) {
    if (auto parsed = parse_override(overrides[i], problems, i)) {
      apply_override(*parsed, config_schema(), &root, problems);
    }
  }
  return root;
}

PluginSlot slot_of(const DocNode& slot) {
  PluginSlot s;
  s.plugin = string_at(slot, "plugin");
  s.params = param_set_of(map_at(slot, "params"));
  s.location = slot.location;
  return s;
}

// A rig override set by --set rig.overrides.<path>=v addresses <path> in the rig, so its
// messages name that path once.
void retarget_override_key(DocNode* node, const std::string& rig_path) {
  if (node->location.from_override()) {
    node->location.override_key = rig_path;
  }
  for (auto& item : node->items) {
    retarget_override_key(&item, rig_path);
  }
  for (auto& e : node->entries) {
    if (e.key_location.from_override()) {
      e.key_location.override_key = rig_path;
    }
    retarget_override_key(&e.value, rig_path);
  }
}

RigSelection rig_of(const DocNode& rig) {
  RigSelection r;
  r.file = string_at(rig, "file");
  for (const auto& e : map_at(rig, "overrides").entries) {
    Override o;
    o.path = e.key;
    o.value = e.value;
    o.origin = e.key_location;
    if (o.origin.from_override()) {
      o.origin.override_key = e.key;
    }
    retarget_override_key(&o.value, e.key);
    r.overrides.push_back(std::move(o));
  }
  return r;
}

Config config_of(const DocNode& e) {
  Config c;
  c.config_version = static_cast<int>(int_at(e, "config_version"));
  c.seed = int_at(e, "seed");
  c.plugin_dirs = string_list_at(e, "plugin_dirs");
  c.rig = rig_of(map_at(e, "rig"));
  c.source = slot_of(map_at(e, "source"));
  c.init.timeout_s = double_at(map_at(e, "init"), "timeout_s");

  const DocNode& rt = map_at(e, "runtime");
  c.runtime.mode = string_at(rt, "mode") == "realtime" ? RunMode::kRealtime : RunMode::kOffline;
  c.runtime.strict = bool_at(rt, "strict");
  c.runtime.reorder_window_s = double_at(rt, "reorder_window_s");
  c.runtime.realtime_rate = double_at(rt, "realtime_rate");

  c.fusion = slot_of(map_at(e, "fusion"));

  const DocNode& fe = map_at(e, "frontend");
  c.frontend.stitcher = slot_of(map_at(fe, "stitcher"));
  c.frontend.flare_remover = slot_of(map_at(fe, "flare_remover"));
  c.frontend.segmenter = slot_of(map_at(fe, "segmenter"));
  c.frontend.matcher = slot_of(map_at(fe, "matcher"));
  c.frontend.perception_cache = string_at(fe, "perception_cache");
  const DocNode& kf = map_at(fe, "keyframe");
  c.frontend.keyframe.min_difference = double_at(kf, "min_difference");
  c.frontend.keyframe.cell_size_m = double_at(kf, "cell_size_m");
  c.frontend.keyframe.min_points = static_cast<int>(int_at(kf, "min_points"));
  c.frontend.keyframe.max_translation_m = double_at(kf, "max_translation_m");
  c.frontend.keyframe.max_rotation_deg = double_at(kf, "max_rotation_deg");
  c.frontend.keyframe.max_interval_s = double_at(kf, "max_interval_s");
  const DocNode& tr = map_at(fe, "tracking");
  c.frontend.tracking.local_map_keyframes = static_cast<int>(int_at(tr, "local_map_keyframes"));
  c.frontend.tracking.min_match_points = static_cast<int>(int_at(tr, "min_match_points"));
  c.frontend.tracking.voxel_m = double_at(tr, "voxel_m");
  c.frontend.tracking.match_gate = double_at(tr, "match_gate");
  c.frontend.tracking.match_covariance_scale = double_at(tr, "match_covariance_scale");
  const DocNode& ex = map_at(fe, "extraction");
  c.frontend.extraction.pixel_stride = static_cast<int>(int_at(ex, "pixel_stride"));
  c.frontend.extraction.max_points = static_cast<int>(int_at(ex, "max_points"));
  c.frontend.extraction.skip_flare_pixels = bool_at(ex, "skip_flare_pixels");

  const DocNode& be = map_at(e, "backend");
  c.backend.enabled = bool_at(be, "enabled");
  c.backend.kinematic_constraints = bool_at(be, "kinematic_constraints");
  c.backend.loop_detector = slot_of(map_at(be, "loop_detector"));
  c.backend.loop_query_keyframes = static_cast<int>(int_at(be, "loop_query_keyframes"));
  const DocNode& sm = map_at(be, "submap");
  c.backend.submap.keyframes_per_submap = static_cast<int>(int_at(sm, "keyframes_per_submap"));
  c.backend.submap.next_submap_at = double_at(sm, "next_submap_at");
  c.backend.submap.voxel_m = double_at(sm, "voxel_m");
  const DocNode& pg = map_at(be, "pose_graph");
  c.backend.pose_graph.mode =
      string_at(pg, "mode") == "se3" ? PoseGraphMode::kSe3 : PoseGraphMode::kSe2;
  c.backend.pose_graph.max_iterations = static_cast<int>(int_at(pg, "max_iterations"));
  const std::string loss = string_at(pg, "loop_loss");
  c.backend.pose_graph.loop_loss = loss == "none"    ? LoopLoss::kNone
                                   : loss == "huber" ? LoopLoss::kHuber
                                                     : LoopLoss::kCauchy;
  c.backend.pose_graph.loop_loss_scale = double_at(pg, "loop_loss_scale");

  const DocNode& out = map_at(e, "output");
  c.output.run_dir = string_at(out, "run_dir");
  c.output.save_label_images_every = static_cast<int>(int_at(out, "save_label_images_every"));
  c.output.save_mapping_input = bool_at(out, "save_mapping_input");
  c.output.save_perception = bool_at(out, "save_perception");
  const DocNode& dds = map_at(out, "dds");
  c.output.dds.enabled = bool_at(dds, "enabled");
  c.output.dds.domain_id = static_cast<int>(int_at(dds, "domain_id"));
  c.output.dds.topic_prefix = string_at(dds, "topic_prefix");
  c.output.dds.peers = string_list_at(dds, "peers");
  c.output.dds.publish_odom_tf = bool_at(dds, "publish_odom_tf");
  c.output.dds.deadline_s = double_at(dds, "deadline_s");
  c.output.dds.queue_capacity = static_cast<int>(int_at(dds, "queue_capacity"));
  c.output.dds.wait_for_subscribers = static_cast<int>(int_at(dds, "wait_for_subscribers"));
  c.output.dds.wait_timeout_s = double_at(dds, "wait_timeout_s");
  c.output.dds.linger_s = double_at(dds, "linger_s");

  c.classes.clear();
  for (const auto& item : e.at("classes").items) {
    c.classes.push_back(SemanticClass{static_cast<int>(int_at(item, "id")), string_at(item, "name"),
                                      double_at(item, "spq_weight")});
  }
  return c;
}

// Checks beyond single keys, on what validation could check (keys that failed are absent).
void check_effective(const DocNode& e, std::vector<Problem>* problems) {
  const DocNode* rig = e.find("rig");
  const DocNode* file = rig != nullptr ? rig->find("file") : nullptr;
  if (file != nullptr && file->value && !file->value->as_string().empty() &&
      !source_file_exists(file->value->as_string())) {
    problems->push_back(
        Problem{file->location, "rig.file", "no such file: " + file->value->as_string()});
  }
  const DocNode* frontend = e.find("frontend");
  const DocNode* cache = frontend != nullptr ? frontend->find("perception_cache") : nullptr;
  if (cache != nullptr && cache->value && !cache->value->as_string().empty() &&
      !source_file_exists(cache->value->as_string())) {
    problems->push_back(Problem{cache->location, "frontend.perception_cache",
                                "no such file: " + cache->value->as_string()});
  }
  const DocNode* out = e.find("output");
  const DocNode* dds = out != nullptr ? out->find("dds") : nullptr;
  const DocNode* prefix = dds != nullptr ? dds->find("topic_prefix") : nullptr;
  if (prefix != nullptr && prefix->value) {
    try {
      normalize_topic_prefix(prefix->value->as_string());
    } catch (const std::invalid_argument& err) {
      problems->push_back(Problem{prefix->location, "output.dds.topic_prefix", err.what()});
    }
  }
  const DocNode* peers = dds != nullptr ? dds->find("peers") : nullptr;
  if (peers != nullptr && peers->value && peers->value->type() == AVM_PARAM_STRING_LIST) {
    const std::vector<std::string>& list = peers->value->as_string_list();
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string why = dds_peer_problem(list[i]);
      if (!why.empty()) {
        const Location where = i < peers->items.size() ? peers->items[i].location : peers->location;
        problems->push_back(Problem{where, "output.dds.peers[" + std::to_string(i) + "]", why});
      }
    }
  }
  const DocNode* classes = e.find("classes");
  for (size_t i = 0; classes != nullptr && i < classes->items.size(); ++i) {
    const DocNode* name = classes->items[i].find("name");
    if (name != nullptr && name->value && name->value->as_string().empty()) {
      problems->push_back(Problem{name->location, "classes[" + std::to_string(i) + "].name",
                                  "expected a non-empty class name"});
    }
  }
}

}  // namespace

LoadedConfig load_config(const std::string& path, const std::vector<std::string>& overrides,
                         const PluginSchemas* schemas) {
  const std::string file = display_name(path);
  return load_config_text(read_source_file(file), file, overrides, schemas);
}

LoadedConfig load_config_text(const std::string& text, const std::string& file,
                              const std::vector<std::string>& overrides,
                              const PluginSchemas* schemas) {
  std::vector<Problem> problems;
  const DocNode root = with_overrides(text, file, overrides, &problems);

  ValidationContext context;
  context.schemas = schemas;
  context.base_dir = directory_of(file);
  context.working_dir = working_dir();
  ValidationResult result = validate_document(root, config_schema(), context);
  problems.insert(problems.end(), result.problems.begin(), result.problems.end());
  check_effective(result.effective, &problems);
  if (!problems.empty()) {
    sort_problems(&problems);
    throw ConfigError(std::move(problems));
  }
  LoadedConfig loaded;
  loaded.config = config_of(result.effective);
  loaded.file = file;
  loaded.base_dir = context.base_dir;
  loaded.effective = std::move(result.effective);
  return loaded;
}

std::string print_config(const LoadedConfig& loaded) {
  return "# avm-slam effective configuration: every key, defaults filled in, paths resolved.\n"
         "# Read it back with --config to reproduce the run.\n" +
         emit_document(loaded.effective);
}

std::vector<std::string> plugin_dirs_of(const std::string& path,
                                        const std::vector<std::string>& overrides) {
  const std::string file = display_name(path);
  std::vector<Problem> ignored;
  const DocNode root = with_overrides(read_source_file(file), file, overrides, &ignored);
  std::vector<std::string> dirs;
  const DocNode* list = root.is_map() ? root.find("plugin_dirs") : nullptr;
  if (list == nullptr || !list->is_sequence()) {
    return dirs;
  }
  const std::string base = directory_of(file);
  for (const auto& item : list->items) {
    if (item.is_scalar()) {
      dirs.push_back(resolve_path(item.scalar, base));
    }
  }
  return dirs;
}

}  // namespace avm::config
