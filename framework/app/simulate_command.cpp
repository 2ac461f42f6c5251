// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/app/simulate_command.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "avm/sdk/source.h"
#include "framework/app/command_config.h"
#include "framework/app/exit_codes.h"
#include "framework/config/config_loader.h"
#include "framework/config/registry_plugin_schemas.h"
#include "framework/dataset/dataset_layout.h"
#include "framework/dataset/dataset_recorder.h"
#include "framework/dataset/dataset_writer.h"
#include "framework/dataset/output_folder.h"
#include "framework/dataset/preview_strip.h"
#include "framework/dataset/size_estimate.h"
#include "framework/io/png_file.h"
#include "framework/plugin/plugin_registry.h"
#include "framework/rig/rig_loader.h"
#include "framework/runtime/data_clock.h"
#include "framework/runtime/event_source.h"
#include "framework/runtime/offline_executor.h"

namespace avm::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

int fail(int code, const std::string& message) {
  std::cerr << "avm-slam simulate: " << message << (message.back() == '\n' ? "" : "\n");
  return code;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error("cannot read " + path);
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The nearest existing folder at or above `path`, for the free-space query.
fs::path existing_ancestor(const fs::path& path) {
  fs::path p = fs::absolute(path);
  std::error_code ec;
  while (!p.empty() && !fs::exists(p, ec) && p != p.root_path()) {
    p = p.parent_path();
  }
  return p;
}

std::string dataset_name(const SimulateOptions& o) {
  if (!o.name.empty()) {
    return o.name;
  }
  const fs::path p = fs::absolute(o.out).lexically_normal();
  const std::string name = p.filename().string();
  return name.empty() ? p.parent_path().filename().string() : name;
}

// One progress line: redrawn in place at most 5 times a second on a terminal, one line every
// 10 s otherwise (logs stay short).
class Progress {
 public:
  Progress(int64_t expected_frames, Clock::time_point start)
      : expected_(expected_frames), start_(start), tty_(isatty(fileno(stdout)) != 0) {}

  void update(int64_t frames, uint64_t bytes) {
    const Clock::time_point now = Clock::now();
    const double interval = tty_ ? 0.2 : 10.0;
    if (std::chrono::duration<double>(now - last_).count() < interval) {
      return;
    }
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    std::cout << (tty_ ? "\r" : "") << "simulate: frame " << frames;
    if (expected_ > 0) {
      std::cout << "/" << expected_ << " (" << (100 * frames / expected_) << "%)";
    }
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.1f", elapsed > 0.0 ? frames / elapsed : 0.0);
    std::cout << ", " << dataset::format_bytes(static_cast<double>(bytes)) << " written, " << rate
              << " frames/s" << (tty_ ? "   " : "\n") << std::flush;
    drawn_ = true;
  }
  void done() {
    if (tty_ && drawn_) {
      std::cout << "\n";
    }
  }

 private:
  int64_t expected_;
  Clock::time_point start_;
  Clock::time_point last_ = start_;
  bool tty_;
  bool drawn_ = false;
};

std::string counts_line(const dataset::DatasetCounts& counts) {
  std::string out;
  for (const runtime::Sensor s : runtime::kSensorOrder) {
    if (counts[s] > 0) {
      out += (out.empty() ? "" : ", ") + std::to_string(counts[s]) + " " + runtime::sensor_name(s);
    }
  }
  return out.empty() ? "nothing" : out;
}

}  // namespace

int run_simulate_command(const SimulateOptions& o) {
  const Clock::time_point start = Clock::now();
  CommandConfig setup;
  try {
    setup = load_command_config(o.config, o.sets, o.plugin_dirs);
  } catch (const config::ConfigError& e) {
    return fail(kUsage, e.what());
  }
  const config::LoadedConfig& loaded = setup.loaded;
  const std::unique_ptr<plugin::PluginRegistry>& registry = setup.registry;
  const config::Config& c = loaded.config;
  if (!c.source.enabled()) {
    return fail(kUsage, loaded.file +
                            ": source.plugin is empty; name a source plugin (e.g. --set "
                            "source.plugin=garage_sim)");
  }
  const plugin::PluginLibrary* library = registry->find(AVM_FAMILY_SOURCE, c.source.plugin);
  if (library == nullptr) {
    return fail(kUsage, "source.plugin '" + c.source.plugin +
                            "' is not a discovered source plugin (see avm-slam plugins)");
  }
  const dataset::FolderInspection folder = dataset::inspect_output_folder(o.out);
  if (folder.state == dataset::FolderState::kOther) {
    return fail(kUsage, "refusing to write a dataset into " + o.out + ": it holds " +
                            folder.description + " (choose an empty or new folder)");
  }
  if ((folder.state == dataset::FolderState::kDataset ||
       folder.state == dataset::FolderState::kIncompleteDataset) &&
      !o.force) {
    return fail(kUsage, o.out + " holds " + folder.description + "; pass --force to replace it");
  }

  try {
    runtime::DataClock clock;
    plugin::InstanceOptions instance;
    instance.instance_name = "source";
    instance.thread_budget = o.threads;
    instance.clock = clock.function();
    const plugin::PluginInstance source =
        registry->create(AVM_FAMILY_SOURCE, c.source.plugin, c.source.params, instance);
    const auto client = source.client<sdk::Source, avm_source_table>();

    std::string rig_text = client.rig_yaml();
    std::string rig_origin = "source '" + c.source.plugin + "'";
    if (rig_text.empty()) {
      if (c.rig.file.empty()) {
        return fail(kRuntimeFailure, "source '" + c.source.plugin +
                                         "' carries no rig and the configuration names no "
                                         "rig.file: a dataset needs its rig");
      }
      rig_text = read_file(c.rig.file);
      rig_origin = c.rig.file + " (the source carries no rig)";
    }
    const config::RegistryPluginSchemas schemas(*registry);
    rig::RigLoadOptions rig_options;
    rig_options.accept_unknown_camera_models = true;
    rig::LoadedRig rig;
    try {
      rig = rig::load_rig_text(rig_text, "<rig of " + rig_origin + ">", {}, &schemas, rig_options);
    } catch (const config::ConfigError& e) {
      return fail(kRuntimeFailure, std::string("the rig is invalid:\n") + e.what());
    }

    const uint32_t sensors = client.provided_sensors();
    dataset::SizeEstimateInput size_input;
    size_input.info = client.info();
    size_input.sensors = sensors;
    size_input.max_frames = o.max_frames;
    for (const rig::Camera& camera : rig.rig.cameras) {
      size_input.cameras.push_back({camera.width, camera.height});
    }
    size_input.bev = {rig.rig.bev.width_px, rig.rig.bev.height_px};
    const dataset::SizeEstimate estimate = dataset::estimate_dataset_size(size_input);
    const fs::path volume = existing_ancestor(o.out);
    const double free_bytes = static_cast<double>(fs::space(volume).available);
    if (estimate.known && estimate.bytes > free_bytes) {
      return fail(kRuntimeFailure,
                  "the dataset would need about " + dataset::format_bytes(estimate.bytes) + " (" +
                      std::to_string(estimate.frames) + " frames) but only " +
                      dataset::format_bytes(free_bytes) + " are free on " + volume.string() +
                      "; write fewer frames with --max-frames N or choose another --out");
    }
    std::cout << "source: " << c.source.plugin << " " << library->info().version
              << " (sensors: " << runtime::sensor_mask_names(sensors) << "); rig: " << rig_origin
              << " (" << rig.rig.cameras.size() << " cameras, BEV " << rig.rig.bev.width_px << "x"
              << rig.rig.bev.height_px << ")\n";
    if (estimate.known) {
      std::cout << "estimate: about " << dataset::format_bytes(estimate.bytes) << " for "
                << estimate.frames << " frames; " << dataset::format_bytes(free_bytes) << " free\n";
    } else {
      std::cout << "estimate: unknown (the source does not tell its counts); "
                << dataset::format_bytes(free_bytes) << " free\n";
    }

    dataset::DatasetHeader header;
    header.name = dataset_name(o);
    header.generator =
        std::string("avm-slam simulate ") + AVM_VERSION + " (git " + AVM_GIT_SHA + ")";
    header.seed = c.seed;
    header.source_plugin = c.source.plugin;
    header.source_version = library->info().version;
    for (const rig::Camera& camera : rig.rig.cameras) {
      header.cameras.push_back(camera.name);
    }
    dataset::DatasetWriterOptions writer_options;
    writer_options.replace_previous = o.force;
    dataset::DatasetWriter writer(o.out, header, writer_options);

    Progress progress(estimate.frames, start);
    dataset::RecorderOptions recorder_options;
    recorder_options.frame_sensor =
        (sensors & AVM_SENSOR_CAMERAS) != 0 || (sensors & AVM_SENSOR_BEV) == 0
            ? runtime::Sensor::kCameras
            : runtime::Sensor::kBev;
    recorder_options.max_frames = o.max_frames;
    recorder_options.preview_frame =
        o.preview_frame >= 0 ? o.preview_frame : std::max<int64_t>(0, estimate.frames / 2);
    runtime::ReorderOptions reorder;
    reorder.reorder_window_ns =
        static_cast<int64_t>(std::llround(c.runtime.reorder_window_s * 1e9));
    reorder.strict_stamps = c.runtime.strict;
    recorder_options.stop_after_ns = reorder.reorder_window_ns;
    recorder_options.on_frame = [&progress](int64_t frames, const dataset::DatasetWriter& w) {
      progress.update(frames, w.bytes_written());
    };
    dataset::DatasetRecorder recorder(&writer, header.cameras, recorder_options);
    runtime::RunSummary run;
    try {
      run = runtime::OfflineExecutor(reorder, &clock)
                .run(recorder.limit(runtime::sdk_event_source(client)), recorder);
    } catch (const std::exception& e) {
      progress.done();
      return fail(kRuntimeFailure, std::string(e.what()) + "\n" + o.out + " is incomplete (" +
                                       dataset::kIncompleteMarker + " marks it)");
    }
    progress.done();

    if (!recorder.preview().empty()) {
      std::vector<uint8_t> png;
      io::encode_png(dataset::compose_preview(recorder.preview()).view(), &png);
      writer.write_extra(dataset::kPreviewFile, png);
    } else {
      std::cerr << "warning: no preview.png: frame " << recorder_options.preview_frame
                << " was not reached (" << recorder.frames() << " frames written)\n";
    }
    std::vector<dataset::TruthFile> truth;
    for (const auto& f : client.truth_files()) {
      truth.push_back(
          {f.relative_path, std::string(reinterpret_cast<const char*>(f.data), f.size)});
    }
    writer.finish(rig_text, truth);

    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    char time_text[32];
    std::snprintf(time_text, sizeof time_text, "%.1f s", seconds);
    std::cout << "dataset: " << o.out << " ('" << header.name << "'): " << recorder.frames()
              << " frames; " << counts_line(writer.counts()) << "; "
              << dataset::format_bytes(static_cast<double>(writer.bytes_written())) << " in "
              << time_text << "\n"
              << "sensors: " << run.counts.summary() << "\n";
    if (writer.images_without_truth() > 0) {
      std::cerr << "warning: " << writer.images_without_truth()
                << " image stamps have no ground-truth pose (truth/image_poses.tum lacks them)\n";
    }
  } catch (const std::exception& e) {
    return fail(kRuntimeFailure, e.what());
  }
  return kSuccess;
}

void add_simulate_command(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Stream the configured source (e.g. the garage simulator) into a dataset folder: PNG "
      "images, CSV motion data, the rig and ground truth, plus preview.png. The `dataset` "
      "source plugin reads it back.");
  cmd->add_option("-c,--config", o->config,
                  "Configuration file; its source slot names the source plugin (default: the "
                  "built-in configs/default.yaml)");
  cmd->add_option("-o,--out", o->out,
                  "The dataset folder (new, empty, or a previous dataset "
                  "with --force)")
      ->required();
  cmd->add_option("--max-frames", o->max_frames,
                  "Write only the first N image frames and the other sensors up to the last "
                  "one's stamp (0 = all)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--set", o->sets,
                  "Override one key, e.g. --set source.params.seed=3 (repeatable; in order)");
  cmd->add_option("--plugin-dir", o->plugin_dirs,
                  "Search this folder for plugins first (repeatable)");
  cmd->add_option("--threads", o->threads,
                  "Thread budget of the source; the dataset's bytes do not depend on it")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--preview-frame", o->preview_frame,
                  "Index (from 0) of the frame preview.png shows (default: the middle frame)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--name", o->name, "dataset.yaml's name (default: the folder's name)");
  cmd->add_flag("--force", o->force, "Replace a previous dataset in --out");
  cmd->footer(
      "The layout (dataset.yaml, rig.yaml, imu.csv, wheels.csv, cameras.csv, bev.csv, "
      "cameras/<camera>/<stamp_ns>.png, bev/, truth/, preview.png), every column and unit, and "
      "how to convert a recorded dataset: docs/dataset.md.\n"
      "Before writing, the size is estimated from the source's counts and the rig's image "
      "sizes; the command refuses when it exceeds the free disk space (--max-frames lowers "
      "it). dataset.yaml is written last: a folder with dataset.incomplete is half-written.\n"
      "Read it back with the source plugin `dataset`: "
      "avm-slam run --config configs/dataset.yaml --set source.params.path=DIR.\n"
      "Exit codes: 0 success, 1 runtime failure (source error, too little disk space), 2 usage "
      "or configuration error (including an --out that holds other files).");
  cmd->callback([o, exit_code] { *exit_code = run_simulate_command(*o); });
}

}  // namespace avm::app
