// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/app/eval_perception_command.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"
#include "framework/app/command_config.h"
#include "framework/app/exit_codes.h"
#include "framework/app/perception_evaluation.h"
#include "framework/config/config_loader.h"
#include "framework/config/registry_plugin_schemas.h"
#include "framework/rig/rig_loader.h"

namespace avm::app {
namespace {

struct EvalPerceptionOptions {
  std::string config;
  std::vector<std::string> sets;
  std::vector<std::string> plugin_dirs;
  std::string json;
  PerceptionEvaluationOptions evaluation;
};

int fail(int code, const std::string& message) {
  std::cerr << "avm-slam eval-perception: " << message << (message.back() == '\n' ? "" : "\n");
  return code;
}

std::string fixed(double v, int digits = 3) {
  if (!std::isfinite(v)) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

void print_table(const char* title, const std::vector<VariantScore>& scores,
                 const std::vector<config::SemanticClass>& classes) {
  std::cout << title << "\n  input          mIoU";
  for (const config::SemanticClass& k : classes) {
    if (k.id > 0) std::cout << "  " << k.name;
  }
  std::cout << "\n";
  for (const VariantScore& s : scores) {
    std::printf("  %-13s  %5s", s.name.c_str(), fixed(s.metrics.mean_marking_iou).c_str());
    for (const config::SemanticClass& k : classes) {
      if (k.id <= 0) continue;
      const double v = k.id < static_cast<int>(s.metrics.iou.size()) ? s.metrics.iou[k.id] : NAN;
      std::printf("  %*s", static_cast<int>(k.name.size()), fixed(v).c_str());
    }
    std::printf("\n");
  }
}

int run_eval_perception(const EvalPerceptionOptions& o) {
  CommandConfig setup;
  try {
    setup = load_command_config(o.config, o.sets, o.plugin_dirs);
  } catch (const config::ConfigError& e) {
    return fail(kUsage, e.what());
  }
  const config::LoadedConfig& loaded = setup.loaded;
  const std::unique_ptr<plugin::PluginRegistry>& registry = setup.registry;
  const config::Config& c = loaded.config;
  if (!c.source.enabled()) return fail(kUsage, "source.plugin is empty");
  try {
    const config::RegistryPluginSchemas schemas(*registry);
    rig::LoadedRig rig;
    if (!c.rig.file.empty()) {
      rig = rig::load_rig(c.rig.file, c.rig.overrides, &schemas);
    } else {
      plugin::InstanceOptions probe;
      probe.instance_name = "source";
      const plugin::PluginInstance source =
          registry->create(AVM_FAMILY_SOURCE, c.source.plugin, c.source.params, probe);
      const std::string text = source.client<sdk::Source, avm_source_table>().rig_yaml();
      if (text.empty()) return fail(kUsage, "the source carries no rig and rig.file is empty");
      rig = rig::load_rig_text(text, "<source " + c.source.plugin + ">/rig.yaml", c.rig.overrides,
                               &schemas);
    }
    const PerceptionEvaluation e = evaluate_perception(*registry, c, rig.rig, o.evaluation);
    std::cout << "eval-perception: " << loaded.file << "; rig " << rig.file << "\n"
              << "frames: " << e.bev_frames << " BEV frames read, " << e.sampled_frames
              << " scored, " << e.flare_heavy_frames << " flare-heavy (mean truth flare coverage "
              << fixed(100 * e.mean_flare_fraction_heavy, 1) << " %)\n";
    print_table("segmentation IoU, flare-heavy frames:", e.flare_heavy, c.classes);
    print_table("segmentation IoU, all scored frames:", e.all_frames, c.classes);
    if (c.frontend.flare_remover.enabled()) {
      std::cout << "flare mask IoU: " << fixed(e.flare_mask_iou) << " (flare-heavy), "
                << fixed(e.flare_mask_iou_all) << " (all); flare removal closes "
                << fixed(100 * e.gap_closed, 1) << " % of the flared-to-flare-free mIoU gap\n";
    }
    if (e.stitched) {
      const eval::TileAlignment& a = e.stitch_alignment;
      std::cout << "stitcher: " << a.within(2.0) << " of " << a.tiles()
                << " textured tiles within 5 m shifted <= 2 px against the source's BEV ("
                << fixed(100 * a.fraction_within(2.0), 1) << " %); median "
                << fixed(a.quantile(0.5)) << " px, p95 " << fixed(a.quantile(0.95)) << " px\n";
    }
    std::cout << "time per frame: flare removal " << fixed(e.flare_removal_ms, 1)
              << " ms, segmentation " << fixed(e.segmentation_ms, 1) << " ms ("
              << o.evaluation.threads << " thread(s); wall clock)\n";
    if (!o.json.empty()) {
      nlohmann::json j = to_json(e);
      j["config"] = loaded.file;
      j["sets"] = o.sets;
      j["every"] = o.evaluation.every_n;
      j["flare_heavy_fraction"] = o.evaluation.flare_heavy_fraction;
      std::ofstream(o.json) << j.dump(2) << "\n";
    }
  } catch (const config::ConfigError& e) {
    return fail(kUsage, e.what());
  } catch (const std::invalid_argument& e) {
    return fail(kUsage, e.what());
  } catch (const std::exception& e) {
    return fail(kRuntimeFailure, e.what());
  }
  return kSuccess;
}

}  // namespace

void add_eval_perception_command(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<EvalPerceptionOptions>();
  CLI::App* cmd = app.add_subcommand(
      "eval-perception",
      "Score the configured flare remover and segmenter on a source with truth images (the "
      "garage simulator): segmentation IoU on the flared BEV, after flare removal and on the "
      "flare-free BEV, and the flare-mask IoU.");
  cmd->add_option("-c,--config", o->config,
                  "Configuration file (default: the built-in configs/default.yaml); its source "
                  "must stream bev and truth_images");
  cmd->add_option("--set", o->sets, "Override one key, e.g. --set source.params.seed=7");
  cmd->add_option("--plugin-dir", o->plugin_dirs, "Search this folder for plugins first");
  cmd->add_option("--every", o->evaluation.every_n, "Score every n-th BEV frame")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--max-frames", o->evaluation.max_frames, "Read at most N BEV frames (0 = all)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--flare-heavy", o->evaluation.flare_heavy_fraction,
                  "Share of scored frames, by truth flare coverage, kept as flare-heavy")
      ->check(CLI::Range(1e-6, 1.0));
  cmd->add_option("--threads", o->evaluation.threads, "Thread budget of each plugin")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--json", o->json, "Also write the figures to this JSON file");
  cmd->footer(
      "Flare-heavy frames: the scored frames whose truth flare mask covers the largest share of "
      "the scored pixels. The flare remover sees every BEV frame; the segmenter the scored "
      "ones. docs/results.md is written from these figures by scripts/frontend_results.py.\n"
      "Exit codes: 0 success, 1 runtime failure, 2 usage or configuration error.");
  cmd->callback([o, exit_code] { *exit_code = run_eval_perception(*o); });
}

}  // namespace avm::app
