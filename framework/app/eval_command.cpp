// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/app/eval_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "framework/app/exit_codes.h"
#include "framework/app/run_report.h"
#include "framework/eval/run_evaluation.h"
#include "framework/eval/run_plots.h"
#include "framework/io/run_directory.h"

namespace avm::app {
namespace {

namespace fs = std::filesystem;

struct EvalOptions {
  std::string run;
  std::string truth;  // "" = <run>/truth
  std::string out;    // "" = <run>/eval
  bool plots = true;
};

int fail(int code, const std::string& message) {
  std::cerr << "avm-slam eval: " << message << "\n";
  return code;
}

int evaluate(const EvalOptions& o) {
  const fs::path run(o.run);
  if (!fs::is_regular_file(run / io::kRunManifestFile)) {
    return fail(kUsage, run.string() + ": not a run directory (no manifest.json)");
  }
  const eval::RunFiles files(run, o.truth.empty() ? run / "truth" : fs::path(o.truth));
  if (!fs::is_directory(files.truth)) {
    return fail(kUsage, files.truth.string() + ": no such truth directory");
  }
  const fs::path out = o.out.empty() ? run / "eval" : fs::path(o.out);
  try {
    eval::RunEvaluationOptions options;
    options.bev = run_bev_box(run);
    const eval::RunEvaluation e = eval::evaluate_run(files, options);
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) return fail(kRuntimeFailure, out.string() + ": cannot create: " + ec.message());
    const fs::path json_file = out / "eval.json";
    std::ofstream json(json_file);
    json << eval::to_json(e).dump(2) << "\n";
    if (!json) return fail(kRuntimeFailure, json_file.string() + ": cannot write");
    const fs::path verdicts_file = out / "loop_verdicts.csv";
    const fs::path opportunities_file = out / "loop_opportunities.csv";
    if (e.loops) {
      eval::write_loop_verdicts(*e.loops, verdicts_file);
      eval::write_loop_opportunities(*e.loops, opportunities_file);
    }
    std::cout << "run: " << run.string() << " (truth " << files.truth.string() << ")\n";
    for (const std::string& line : eval::summary_lines(e)) std::cout << line << "\n";
    std::cout << "figures: " << json_file.string();
    if (e.loops) std::cout << ", " << verdicts_file.string() << ", " << opportunities_file.string();
    if (o.plots) {
      for (const fs::path& p : eval::write_run_plots(e, out)) std::cout << ", " << p.string();
    }
    std::cout << "\n";
  } catch (const std::exception& e) {
    return fail(kRuntimeFailure, e.what());
  }
  return kSuccess;
}

}  // namespace

void add_eval_command(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand(
      "eval",
      "Evaluate a finished run from its run directory and ground truth alone: ATE (SE(2) and "
      "SE(3) alignment), RPE, drift, map accuracy (surveyed points, the paper's Table II, and "
      "dense against the marking map), segmentation IoU, loop precision and recall, and each "
      "stage's frames per second; writes eval.json, loop_verdicts.csv, loop_opportunities.csv "
      "and PNG plots.");
  cmd->add_option("--run", o->run, "The run directory (from avm-slam run or avm-slam map)")
      ->required();
  cmd->add_option("--truth", o->truth,
                  "The ground-truth folder: trajectory.tum, and where present labels/, "
                  "flare_mask/, surveyed_points.csv, vector_map.json (default: RUN/truth)");
  cmd->add_option("--out", o->out, "Where eval.json and the plots go (default: RUN/eval)");
  cmd->add_flag("!--no-plots", o->plots, "Write eval.json (and the loop CSVs) only");
  cmd->footer(
      "Plots: trajectory.png (estimates SE(2)-aligned over the truth), error_along_path.png "
      "(ATE error against ground-truth path length), map_over_truth.png (map points through the "
      "map trajectory's SE(2) alignment over the truth's marking polygons). loop_verdicts.csv: "
      "every loop candidate with its score and its translation and yaw error against the truth; "
      "loop_opportunities.csv: every revisiting keyframe, whether a true loop closed there, and "
      "how many of its candidates were true. "
      "A part whose inputs the run lacks (no back-end, no loop detector, no sampled labels) is "
      "listed as not evaluated. The metrics are defined in docs/evaluation.md.\n"
      "Exit codes: 0 success, 1 runtime failure (unreadable or malformed file), 2 usage error.");
  cmd->callback([o, exit_code] { *exit_code = evaluate(*o); });
}

}  // namespace avm::app
