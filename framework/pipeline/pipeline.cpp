// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/pipeline/pipeline.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <thread>

#include "avm/sdk/sdk.h"
#include "framework/config/document_emitter.h"
#include "framework/config/registry_plugin_schemas.h"
#include "framework/frontend/perception.h"
#include "framework/frontend/perception_cache.h"
#include "framework/frontend/stage_timer.h"
#include "framework/frontend/tracker.h"
#include "framework/io/stamped_pose.h"
#include "framework/pipeline/label_samples.h"
#include "framework/pipeline/live_outputs.h"
#include "framework/pipeline/loop_closure.h"
#include "framework/pipeline/mapping_stage.h"
#include "framework/rig/rig_loader.h"
#include "framework/rig/sdk_rig.h"
#include "framework/runtime/data_clock.h"
#include "framework/runtime/event_source.h"
#include "framework/runtime/offline_executor.h"
#include "framework/runtime/real_time_executor.h"
#include "framework/runtime/sensor_event.h"

namespace avm::pipeline {
namespace {

using nlohmann::json;

io::StampedPose to_stamped_pose(const avm_stamped_pose& p) {
  io::StampedPose out;
  out.stamp_ns = p.stamp_ns;
  out.p_ref_body = {p.pose.translation[0], p.pose.translation[1], p.pose.translation[2]};
  out.q_ref_body = Eigen::Quaterniond(p.pose.rotation_xyzw[3], p.pose.rotation_xyzw[0],
                                      p.pose.rotation_xyzw[1], p.pose.rotation_xyzw[2]);
  return out;
}

io::StampedPose to_stamped_pose(int64_t stamp_ns, const Eigen::Isometry3d& T) {
  io::StampedPose out;
  out.stamp_ns = stamp_ns;
  out.p_ref_body = T.translation();
  out.q_ref_body = Eigen::Quaterniond(T.rotation()).normalized();
  return out;
}

// Routes dispatched events: the gate sees each first; motion samples always reach the fusion
// mode; an image frame gets a predicted pose once initialized and goes through perception, and
// with a tracker its semantic points are tracked (tracker.h); ground truth is only recorded.
// Without a fusion mode (fusion and gate null) the data is only counted, perceived and recorded.
class PipelineConsumer : public runtime::EventConsumer {
 public:
  PipelineConsumer(const sdk::FusionMode* fusion, runtime::InitializationGate* gate,
                   frontend::Perception* perception, frontend::Tracker* tracker,
                   MappingStage* mapping, LabelSamples* samples, LiveOutputs* live,
                   RunProgress* progress, const frontend::PerceptionCache* cache,
                   frontend::PerceptionCacheWriter* cache_writer)
      : fusion_(fusion),
        gate_(gate),
        perception_(perception),
        tracker_(tracker),
        mapping_(mapping),
        samples_(samples),
        live_(live),
        progress_(progress),
        cache_(cache),
        cache_writer_(cache_writer) {}

  void consume(const runtime::SensorEvent& event) override {
    const bool motion =
        event.sensor == runtime::Sensor::kImu || event.sensor == runtime::Sensor::kWheels;
    if (cache_ != nullptr && motion) {
      replay_cached_frames(event.stamp_ns);
    }
    if (gate_ != nullptr) {
      gate_->observe(event);
    }
    switch (event.sensor) {
      case runtime::Sensor::kImu:
        if (fusion_ != nullptr) {
          fusion_->add_imu(event.imu);
        }
        break;
      case runtime::Sensor::kWheels:
        if (fusion_ != nullptr) {
          fusion_->add_wheels(event.wheels);
        }
        break;
      case runtime::Sensor::kCameras:
      case runtime::Sensor::kBev:
        on_image(event, nullptr);
        break;
      case runtime::Sensor::kGroundTruth:
        truth_.push_back(to_stamped_pose(event.ground_truth));
        break;
      case runtime::Sensor::kTruthImages: {
        const std::vector<avm_image_view> views = image_views(event);
        samples_->on_truth(event.stamp_ns, views.data(), views.size());
        break;
      }
    }
    if (motion) {
      ++motion_samples_;
      last_motion_stamp_ns_ = event.stamp_ns;
    }
  }

  // After the source's last event: the cached frames recorded after its last motion sample.
  // Throws sdk::Error when cached frames are left over (the cache is from a longer drive).
  void finish_cached_frames() {
    if (cache_ == nullptr) return;
    replay_cached_frames(std::numeric_limits<int64_t>::max());
    if (next_cached_ < cache_->frames.size()) {
      throw sdk::Error(
          AVM_ERROR_RUNTIME,
          "frontend.perception_cache: " + std::to_string(cache_->frames.size() - next_cached_) +
              " cached frames from t=" +
              runtime::format_stamp(cache_->frames[next_cached_].stamp_ns) +
              " s lie beyond this source's motion data (" + std::to_string(motion_samples_) +
              " samples): the cache was recorded from another drive");
    }
  }

  int64_t points() const { return points_; }
  int64_t cached_frames() const { return static_cast<int64_t>(next_cached_); }

  int64_t images() const { return images_; }
  const std::vector<io::StampedPose>& trajectory() const { return trajectory_; }
  const std::vector<io::StampedPose>& tracked() const { return tracked_; }
  const std::vector<frontend::Keyframe>& keyframes() const { return keyframes_; }
  const std::string& tracking_csv() const { return tracking_csv_; }
  // Wall time per frame in the tracker, and in the whole front-end (perception and tracking).
  const frontend::StageTimer& tracking_time() const { return tracking_time_; }
  const frontend::StageTimer& frontend_time() const { return frontend_time_; }
  const std::vector<io::StampedPose>& truth() const { return truth_; }

 private:
  void check_pose(const avm_stamped_pose& p, int64_t stamp_ns) const {
    double norm2 = 0.0;
    bool finite = true;
    for (double t : p.pose.translation) finite = finite && std::isfinite(t);
    for (double q : p.pose.rotation_xyzw) {
      finite = finite && std::isfinite(q);
      norm2 += q * q;
    }
    if (!finite || std::abs(norm2 - 1.0) > 1e-6) {
      throw sdk::Error(AVM_ERROR_RUNTIME, "fusion mode '" + gate_->fusion_mode() +
                                              "' predicted an invalid pose at " +
                                              runtime::format_stamp(stamp_ns) +
                                              " s (non-finite or non-unit quaternion)");
    }
  }

  static std::vector<avm_image_view> image_views(const runtime::SensorEvent& event) {
    std::vector<avm_image_view> views;
    for (const sdk::Image& image : event.images) {
      views.push_back(image.view());
    }
    return views;
  }

  // An image frame, or a cached frame's stand-in event with its perception: the prediction
  // at its stamp, then perception (or the cached points) and tracking.
  void on_image(const runtime::SensorEvent& event, const frontend::PerceptionFrame* cached) {
    ++images_;
    // A source giving both camera sets and BEV frames gives them at the same stamps: one
    // pose per image stamp.
    if (gate_ != nullptr && gate_->initialized() &&
        (trajectory_.empty() || trajectory_.back().stamp_ns < event.stamp_ns)) {
      const avm_stamped_pose T_odom_base = fusion_->predict(event.stamp_ns);
      check_pose(T_odom_base, event.stamp_ns);
      trajectory_.push_back(to_stamped_pose(T_odom_base));
      if (live_ != nullptr && tracker_ == nullptr) {
        live_->on_pose(event.stamp_ns, rig::from_avm_pose(T_odom_base.pose), T_odom_base.covariance,
                       false);
      }
    } else if (live_ != nullptr && gate_ != nullptr && !gate_->initialized()) {
      live_->on_unposed_frame(event.stamp_ns);
    }
    if (cached != nullptr) {
      points_ += static_cast<int64_t>(cached->points.count);
      if (tracker_ != nullptr && gate_->initialized()) track(*cached);
    } else {
      perceive(event);
    }
    if (progress_ != nullptr) progress_->on_frame(event.stamp_ns, RunProgress::Clock::now());
  }

  // The cached frames recorded after exactly motion_samples_ motion samples, before the next
  // one (at `next_motion_stamp_ns`); the stamps must fit between the two samples.
  void replay_cached_frames(int64_t next_motion_stamp_ns) {
    while (next_cached_ < cache_->frames.size() &&
           cache_->frames[next_cached_].motion_samples_before <= motion_samples_) {
      const frontend::CachedFrame& f = cache_->frames[next_cached_++];
      if (f.motion_samples_before < motion_samples_ || f.stamp_ns < last_motion_stamp_ns_ ||
          f.stamp_ns > next_motion_stamp_ns) {
        throw sdk::Error(AVM_ERROR_RUNTIME,
                         "frontend.perception_cache: the cached frame at t=" +
                             runtime::format_stamp(f.stamp_ns) +
                             " s does not fit this source's "
                             "motion data (recorded after " +
                             std::to_string(f.motion_samples_before) + " motion samples; here " +
                             std::to_string(motion_samples_) +
                             " samples end at t=" + runtime::format_stamp(last_motion_stamp_ns_) +
                             " s): the cache was recorded from another drive");
      }
      runtime::SensorEvent stand_in;
      stand_in.sensor = runtime::Sensor::kBev;
      stand_in.stamp_ns = f.stamp_ns;
      if (gate_ != nullptr) gate_->observe(stand_in);
      frontend::PerceptionFrame frame;
      frame.stamp_ns = f.stamp_ns;
      frame.points = {f.stamp_ns, f.points.data(), f.points.size()};
      on_image(stand_in, &frame);
    }
  }

  void perceive(const runtime::SensorEvent& event) {
    if (perception_ == nullptr) {
      return;
    }
    const auto start = frontend::StageTimer::Clock::now();
    const frontend::PerceptionInput input = perception_->input();
    const frontend::PerceptionFrame* frame = nullptr;
    if (input == frontend::PerceptionInput::kCameras && event.sensor == runtime::Sensor::kCameras) {
      const std::vector<avm_image_view> views = image_views(event);
      frame = &perception_->from_cameras(event.stamp_ns, views.data(), views.size());
    } else if (input == frontend::PerceptionInput::kBev && event.sensor == runtime::Sensor::kBev) {
      frame = &perception_->from_bev(event.images.front().view());
    }
    if (frame != nullptr) {
      points_ += static_cast<int64_t>(frame->points.count);
      if (cache_writer_ != nullptr) {
        cache_writer_->append(frame->stamp_ns, motion_samples_, frame->points);
      }
      samples_->on_frame(*frame);
      if (tracker_ != nullptr && gate_->initialized()) {
        track(*frame);
      }
      frontend_time_.add_since(start);
    }
  }

  void track(const frontend::PerceptionFrame& frame) {
    const auto start = frontend::StageTimer::Clock::now();
    const frontend::TrackedFrame& t = tracker_->track(frame.stamp_ns, frame.points);
    tracking_time_.add_since(start);
    tracked_.push_back(to_stamped_pose(t.stamp_ns, t.T_odom_base));
    if (live_ != nullptr) {
      live_->on_pose(t.stamp_ns, t.T_odom_base, t.covariance, t.matched);
    }
    if (t.keyframe_id >= 0) {
      // The run directory lists keyframes; their points go to the map, not here.
      const frontend::Keyframe& kf = tracker_->local_keyframes().back();
      frontend::Keyframe listed;
      listed.id = kf.id;
      listed.stamp_ns = kf.stamp_ns;
      listed.T_odom_base = kf.T_odom_base;
      listed.reason = kf.reason;
      listed.difference = kf.difference;
      listed.point_count = kf.point_count;
      keyframes_.push_back(std::move(listed));
      if (mapping_ != nullptr) {
        mapping_->on_keyframe(t, kf);
      }
    }
    const avm_match_result& m = t.match;
    char line[384];
    std::snprintf(line, sizeof(line), "%s,%d,%d,%d,%.4f,%.4f,%.6g,%d,%.6g,%.6g,%d,%s\n",
                  runtime::format_stamp(t.stamp_ns).c_str(), t.attempted ? 1 : 0, t.matched ? 1 : 0,
                  t.attempted ? m.iterations : 0, t.attempted ? m.score : 0.0,
                  t.attempted ? m.rmse : 0.0, t.attempted ? m.min_eigenvalue : 0.0,
                  t.attempted ? m.degenerate : 0, t.mahalanobis2, t.match_inflation,
                  static_cast<int>(frame.points.count),
                  t.keyframe_id >= 0 ? frontend::keyframe_reason_name(t.keyframe.reason) : "");
    tracking_csv_ += line;
  }

  const sdk::FusionMode* fusion_;
  runtime::InitializationGate* gate_;
  frontend::Perception* perception_;
  frontend::Tracker* tracker_;
  MappingStage* mapping_;
  LabelSamples* samples_;
  LiveOutputs* live_;                              // null without DDS
  RunProgress* progress_;                          // null: no progress line
  const frontend::PerceptionCache* cache_;         // null: perceive the source's images
  frontend::PerceptionCacheWriter* cache_writer_;  // null: record nothing
  size_t next_cached_ = 0;
  uint64_t motion_samples_ = 0;  // IMU and wheel events consumed
  int64_t last_motion_stamp_ns_ = std::numeric_limits<int64_t>::min();
  std::vector<io::StampedPose> tracked_;
  std::vector<frontend::Keyframe> keyframes_;
  std::string tracking_csv_;
  frontend::StageTimer tracking_time_;
  frontend::StageTimer frontend_time_;
  int64_t points_ = 0;
  int64_t images_ = 0;
  std::vector<io::StampedPose> trajectory_;
  std::vector<io::StampedPose> truth_;
};

// What a perception cache records of the source it was perceived from: the plugin and every
// parameter but `streams` (a replay streams no images, and may stream other truth).
std::vector<std::string> source_lines(const config::PluginSlot& source) {
  std::vector<std::string> lines = {"plugin=" + source.plugin};
  for (size_t i = 0; i < source.params.size(); ++i) {
    if (source.params.name(i) == "streams") continue;
    lines.push_back(source.params.name(i) + "=" +
                    config::format_param_value(source.params.value(i)));
  }
  return lines;
}

// The cache a run replays, checked against its source. Throws sdk::invalid_argument naming
// the file for a cache from another source or a source that streams images.
std::optional<frontend::PerceptionCache> load_perception_cache(const PipelineOptions& options,
                                                               uint32_t provided_sensors) {
  const std::string& path = options.frontend.perception_cache;
  if (path.empty()) return std::nullopt;
  constexpr uint32_t kImages = AVM_SENSOR_CAMERAS | AVM_SENSOR_BEV;
  if ((provided_sensors & kImages) != 0) {
    throw sdk::invalid_argument(
        "frontend.perception_cache replays perception: the source must stream no images "
        "(e.g. --set 'source.params.streams=[imu, wheels, ground_truth]')");
  }
  try {
    frontend::PerceptionCache cache = frontend::read_perception_cache(path);
    const std::string difference =
        frontend::source_difference(cache.source, source_lines(options.source));
    if (!difference.empty()) {
      throw sdk::invalid_argument("frontend.perception_cache " + path + ": " + difference);
    }
    return cache;
  } catch (const std::runtime_error& e) {
    throw sdk::invalid_argument(e.what());
  }
}

json counts_json(const runtime::RunCounts& counts) {
  json out = json::object();
  for (const runtime::Sensor s : runtime::kSensorOrder) {
    const runtime::SensorCounts& c = counts[s];
    if (c.read == 0) continue;
    out[runtime::sensor_name(s)] = {{"read", c.read},
                                    {"dispatched", c.dispatched},
                                    {"dropped_not_increasing", c.dropped_not_increasing},
                                    {"dropped_late", c.dropped_late}};
  }
  return out;
}

// The source's rig, validated like a rig file, into the run directory.
rig::LoadedRig write_source_rig(const plugin::PluginRegistry& registry,
                                const PipelineOptions& options, const sdk::Source& source,
                                const io::RunDirectory& run) {
  const std::string text = source.rig_yaml();
  if (text.empty()) {
    throw sdk::invalid_argument("the configuration names no rig file (rig.file) and source '" +
                                options.source.plugin + "' carries no rig");
  }
  const config::RegistryPluginSchemas schemas(registry);
  const rig::LoadedRig loaded = rig::load_rig_text(
      text, "<source " + options.source.plugin + ">/rig.yaml", options.rig_overrides, &schemas);
  run.write_text("rig.yaml", rig::print_rig(loaded));
  return loaded;
}

// "<where> (4 cameras, BEV 1354x1632)".
std::string rig_summary(const rig::LoadedRig& loaded) {
  return loaded.file + " (" + std::to_string(loaded.rig.cameras.size()) + " cameras, BEV " +
         std::to_string(loaded.rig.bev.width_px) + "x" + std::to_string(loaded.rig.bev.height_px) +
         ")";
}

// The source's static ground truth, verbatim under truth/.
void write_truth_files(const sdk::Source& source, const io::RunDirectory& run) {
  for (const sdk::Source::TruthFileView& file : source.truth_files()) {
    const std::filesystem::path path(file.relative_path);
    if (path.empty() || path.is_absolute() ||
        std::find(path.begin(), path.end(), "..") != path.end()) {
      throw sdk::invalid_argument("source truth file '" + file.relative_path +
                                  "': not a relative path inside truth/");
    }
    run.write_text("truth/" + file.relative_path,
                   std::string(reinterpret_cast<const char*>(file.data), file.size));
  }
}

frontend::TrackerOptions tracker_options(const config::FrontendOptions& f) {
  frontend::TrackerOptions o;
  o.keyframe.min_difference = f.keyframe.min_difference;
  o.keyframe.cell_size_m = f.keyframe.cell_size_m;
  o.keyframe.min_points = f.keyframe.min_points;
  o.keyframe.max_translation_m = f.keyframe.max_translation_m;
  o.keyframe.max_rotation_deg = f.keyframe.max_rotation_deg;
  o.keyframe.max_interval_s = f.keyframe.max_interval_s;
  o.local_map_keyframes = f.tracking.local_map_keyframes;
  o.min_match_points = f.tracking.min_match_points;
  o.voxel_m = f.tracking.voxel_m;
  o.match_gate = f.tracking.match_gate;
  o.match_covariance_scale = f.tracking.match_covariance_scale;
  return o;
}

// trajectory.tum (tracked), keyframes.tum, keyframes.csv and tracking.csv.
void write_tracking(const PipelineConsumer& consumer, const PipelineOptions& options,
                    const io::RunDirectory& run) {
  const std::string how =
      options.frontend.matcher.enabled()
          ? "fusion prediction refined by matcher '" + options.frontend.matcher.plugin + "'"
          : "fusion prediction; no matcher configured";
  run.write_trajectory("trajectory.tum", consumer.tracked(),
                       {"T_odom_base of base_link at each perception frame, tracked (" + how + ")",
                        "stamp tx ty tz qx qy qz qw"});
  std::vector<io::StampedPose> poses;
  std::string csv =
      "# keyframes of the tracking front-end (docs/run-output.md)\n"
      "id,stamp,reason,difference,points,x,y,yaw\n";
  for (const frontend::Keyframe& kf : consumer.keyframes()) {
    poses.push_back(to_stamped_pose(kf.stamp_ns, kf.T_odom_base));
    const double yaw = std::atan2(kf.T_odom_base.linear()(1, 0), kf.T_odom_base.linear()(0, 0));
    char line[256];
    std::snprintf(line, sizeof(line), "%lld,%s,%s,%.4f,%zu,%.6f,%.6f,%.6f\n",
                  static_cast<long long>(kf.id), runtime::format_stamp(kf.stamp_ns).c_str(),
                  frontend::keyframe_reason_name(kf.reason), kf.difference, kf.point_count,
                  kf.T_odom_base.translation().x(), kf.T_odom_base.translation().y(), yaw);
    csv += line;
  }
  run.write_trajectory("keyframes.tum", poses,
                       {"T_odom_base of each keyframe (tracked)", "stamp tx ty tz qx qy qz qw"});
  run.write_text("keyframes.csv", csv);
  run.write_text("tracking.csv",
                 "# one row per tracked frame (docs/run-output.md)\n"
                 "stamp,attempted,matched,iterations,score,rmse,min_eigenvalue,degenerate,"
                 "mahalanobis2,inflation,points,keyframe\n" +
                     consumer.tracking_csv());
}

plugin::InstanceOptions instance_options(const std::string& slot, const PipelineOptions& options,
                                         const runtime::DataClock& clock) {
  plugin::InstanceOptions o;
  o.instance_name = slot;
  o.thread_budget = options.threads;
  o.clock = clock.function();
  return o;
}

// Logs the topics, then waits for the configured subscribers.
void announce_and_wait(dds::Publisher& publisher, const DdsRunOptions& o) {
  dds::Publisher* p = &publisher;
  spdlog::info("DDS: publishing on domain {}: {}, {}, {}, {}, {}", p->domain_id(),
               dds::topic_name(p->prefix(), dds::Topic::kPose),
               dds::topic_name(p->prefix(), dds::Topic::kOdometry),
               dds::topic_name(p->prefix(), dds::Topic::kTf),
               dds::topic_name(p->prefix(), dds::Topic::kStatus),
               dds::topic_name(p->prefix(), dds::Topic::kMap));
  if (o.wait_for_subscribers > 0) {
    const int matched = p->wait_for_subscribers(o.wait_for_subscribers, o.wait_timeout_s);
    if (matched < o.wait_for_subscribers) {
      spdlog::warn(
          "DDS: {} of {} subscriber(s) after {:.1f} s (output.dds.wait_timeout_s); "
          "starting anyway",
          matched, o.wait_for_subscribers, o.wait_timeout_s);
    } else {
      spdlog::info("DDS: {} subscriber(s) matched", matched);
    }
  }
}

}  // namespace

DdsRunOptions dds_run_options(const config::DdsOptions& dds) {
  DdsRunOptions o;
  o.publisher.domain.domain_id = dds.domain_id;
  o.publisher.domain.peers = dds.peers;
  o.publisher.topic_prefix = dds.topic_prefix;
  o.publisher.publish_odom_tf = dds.publish_odom_tf;
  o.publisher.deadline_s = dds.deadline_s;
  o.publisher.queue_capacity = dds.queue_capacity;
  o.wait_for_subscribers = dds.wait_for_subscribers;
  o.wait_timeout_s = dds.wait_timeout_s;
  o.linger_s = dds.linger_s;
  return o;
}

RunReport run_pipeline(const plugin::PluginRegistry& registry, const PipelineOptions& options,
                       const io::RunDirectory& run) {
  const auto wall_start = std::chrono::steady_clock::now();
  json summary;
  summary["stages_not_run"] = options.stages_not_run;
  summary["fusion_mode"] = options.fusion.plugin;
  summary["source"] = options.source.plugin;
  RunReport report;

  runtime::DataClock clock;
  const plugin::PluginInstance source =
      registry.create(AVM_FAMILY_SOURCE, options.source.plugin, options.source.params,
                      instance_options("source", options, clock));
  const auto source_client = source.client<sdk::Source, avm_source_table>();
  std::optional<rig::Rig> rig = options.rig;
  if (options.rig_from_source) {
    const rig::LoadedRig loaded = write_source_rig(registry, options, source_client, run);
    report.rig = rig_summary(loaded);
    rig = loaded.rig;
  }
  write_truth_files(source_client, run);
  // Every instance created from here on gets the run's rig (plugin guide, "The rig").
  const std::shared_ptr<const sdk::Rig> sdk_rig =
      rig ? std::make_shared<const sdk::Rig>(rig::to_sdk_rig(*rig)) : nullptr;
  const auto with_rig = [&](const std::string& slot) {
    plugin::InstanceOptions o = instance_options(slot, options, clock);
    o.rig = sdk_rig;
    return o;
  };

  const std::optional<frontend::PerceptionCache> cache =
      load_perception_cache(options, source_client.provided_sensors());
  std::optional<frontend::PerceptionCacheWriter> cache_writer;
  if (options.save_perception) cache_writer.emplace(source_lines(options.source));
  std::optional<frontend::Perception> perception;
  const frontend::PerceptionInput input = [&] {
    if (cache) return frontend::PerceptionInput::kNone;  // the cache stands in for perception
    try {
      return frontend::choose_input(options.frontend, source_client.provided_sensors());
    } catch (const std::invalid_argument& e) {
      throw sdk::invalid_argument(e.what());
    }
  }();
  if (input != frontend::PerceptionInput::kNone) {
    if (!rig) {
      throw sdk::invalid_argument("perception needs a rig: set rig.file");
    }
    perception.emplace(registry, options.frontend, options.class_count, *rig, input,
                       with_rig("frontend"));
  }
  LabelSamples samples(&run, options.save_label_images_every);

  std::optional<plugin::PluginInstance> fusion;
  std::optional<sdk::FusionMode> fusion_client;
  std::optional<runtime::InitializationGate> gate;
  if (options.fusion.enabled()) {
    fusion = registry.create(AVM_FAMILY_FUSION_MODE, options.fusion.plugin, options.fusion.params,
                             with_rig("fusion"));
    fusion_client = fusion->client<sdk::FusionMode, avm_fusion_mode_table>();
    gate.emplace(options.fusion.plugin, fusion_client->required_sensors(), options.init);
    summary["initialization"]["required"] =
        runtime::sensor_mask_names(fusion_client->required_sensors());
  }
  std::optional<plugin::PluginInstance> matcher;
  std::optional<sdk::Matcher> matcher_client;
  std::optional<frontend::Tracker> tracker;
  if (options.frontend.matcher.enabled() && !fusion_client) {
    throw sdk::invalid_argument("frontend.matcher '" + options.frontend.matcher.plugin +
                                "' needs a fusion mode for its initial guesses (fusion.plugin)");
  }
  if (fusion_client && (perception || cache)) {
    if (options.frontend.matcher.enabled()) {
      matcher = registry.create(AVM_FAMILY_MATCHER, options.frontend.matcher.plugin,
                                options.frontend.matcher.params, with_rig("frontend.matcher"));
      matcher_client = matcher->client<sdk::Matcher, avm_matcher_table>();
    }
    try {
      tracker.emplace(tracker_options(options.frontend), &*fusion_client,
                      matcher_client ? &*matcher_client : nullptr,
                      frontend::bev_footprint(rig->bev));
    } catch (const std::invalid_argument& e) {
      throw sdk::invalid_argument(e.what());
    }
  }
  const config::PluginSlot& loops = options.backend.loop_detector;
  std::optional<LoopClosure> loop_closure;
  if (loops.enabled()) {
    if (!tracker || !options.backend.enabled) {
      throw sdk::invalid_argument(
          "backend.loop_detector '" + loops.plugin +
          "' needs the mapping back-end: tracking (fusion.plugin and frontend.segmenter) and "
          "backend.enabled: true");
    }
    loop_closure.emplace(registry, options.frontend.matcher, loops, options.classes,
                         with_rig("backend.loop_detector.matcher"),
                         with_rig("backend.loop_detector"));
  }
  // Before the mapping stage: its worker thread calls into `live` until it is joined.
  std::optional<dds::Publisher> publisher;
  std::optional<LiveOutputs> live;
  if (options.dds) {
    if (!fusion_client) {
      throw sdk::invalid_argument("output.dds.enabled: publishing needs poses: set fusion.plugin");
    }
    try {
      publisher.emplace(options.dds->publisher);
    } catch (const std::invalid_argument& e) {
      throw sdk::invalid_argument(e.what());
    } catch (const std::exception& e) {
      throw sdk::Error(AVM_ERROR_RUNTIME, e.what());
    }
    announce_and_wait(*publisher, *options.dds);
    live.emplace(&*publisher, &*fusion_client, &*gate, options.backend.submap.voxel_m);
  }
  std::optional<MappingStage> mapping;
  if (tracker && options.backend.enabled) {
    mapping.emplace(options.backend, options.classes, &*fusion_client,
                    loop_closure ? loop_closure->detector() : nullptr, options.save_mapping_input,
                    /*asynchronous=*/options.real_time);
  }
  if (live && mapping) {
    mapping->set_observer([&live](const mapping::Mapper& mapper, int64_t stamp_ns) {
      live->on_mapping(mapper, stamp_ns);
    });
  }
  PipelineConsumer consumer(fusion_client ? &*fusion_client : nullptr, gate ? &*gate : nullptr,
                            perception ? &*perception : nullptr, tracker ? &*tracker : nullptr,
                            mapping ? &*mapping : nullptr, &samples, live ? &*live : nullptr,
                            options.progress, cache ? &*cache : nullptr,
                            cache_writer ? &*cache_writer : nullptr);
  const runtime::EventSource events = runtime::sdk_event_source(source_client);

  runtime::RunSummary executed;
  json execution;
  if (options.progress != nullptr) {
    const avm_source_info info = source_client.info();
    options.progress->start(info.start_ns, info.end_ns,
                            std::max(info.camera_frames, info.bev_frames),
                            RunProgress::Clock::now());
  }
  try {
    if (options.real_time) {
      runtime::RealTimeOptions rt;
      rt.reorder = options.reorder;
      rt.rate = options.real_time_rate;
      const runtime::RealTimeSummary r =
          runtime::RealTimeExecutor(rt, runtime::WallClock::steady(), &clock).run(events, consumer);
      executed = r.run;
      execution["max_lateness_s"] = static_cast<double>(r.max_lateness_ns) * 1e-9;
      execution["sleeps"] = r.sleeps;
    } else {
      executed = runtime::OfflineExecutor(options.reorder, &clock).run(events, consumer);
    }
    consumer.finish_cached_frames();
    if (gate) {
      gate->finish();
    }
    if (options.progress != nullptr) options.progress->finish();
  } catch (const std::exception& e) {
    if (options.progress != nullptr) options.progress->finish();
    if (publisher) publisher->close();
    summary["status"] = "failed";
    summary["error"] = e.what();
    summary["images"] = consumer.images();
    run.write_json("summary.json", summary);
    throw;
  }

  report.images = consumer.images();
  report.poses = static_cast<int64_t>(consumer.trajectory().size());
  report.initialized_at_ns = gate ? gate->initialized_at_ns() : std::nullopt;
  report.truth_poses = static_cast<int64_t>(consumer.truth().size());
  report.counts_summary = executed.counts.summary();
  report.perception_input = cache ? "cache" : frontend::perception_input_name(input);
  report.perception_frames = perception ? perception->frames() : consumer.cached_frames();
  if (cache_writer) {
    run.write_text(frontend::kPerceptionCacheFile, cache_writer->bytes());
  }
  report.mean_points =
      report.perception_frames > 0
          ? static_cast<double>(consumer.points()) / static_cast<double>(report.perception_frames)
          : 0.0;
  report.label_images = samples.written();

  if (tracker) {
    write_tracking(consumer, options, run);
    report.poses = static_cast<int64_t>(consumer.tracked().size());
    report.keyframes = static_cast<int64_t>(consumer.keyframes().size());
    const frontend::TrackingStats& st = tracker->stats();
    summary["tracking"] = {
        {"frames", st.frames},         {"matched", st.matched},
        {"attempted", st.attempted},   {"degenerate", st.degenerate},
        {"gated", st.gated},           {"keyframes", st.keyframes},
        {"mean_score", st.mean_score}, {"matcher", options.frontend.matcher.plugin}};
    report.tracking = summary["tracking"];
    if (mapping) {
      mapping->finish(consumer.tracked(), run);
      summary["mapping"] = mapping->summary();
      report.mapping = summary["mapping"];
    }
  } else if (fusion) {
    run.write_trajectory("trajectory.tum", consumer.trajectory(),
                         {"T_odom_base of base_link at each image frame (fusion-mode prediction)",
                          "stamp tx ty tz qx qy qz qw"});
  }
  if (live) {
    const std::vector<io::StampedPose>& poses =
        tracker ? consumer.tracked() : consumer.trajectory();
    live->on_finished(poses.empty() ? 0 : poses.back().stamp_ns);
  }
  if (!consumer.truth().empty()) {
    run.write_trajectory("truth/trajectory.tum", consumer.truth(),
                         {"T_world_base ground truth from the source; read only by framework/eval",
                          "stamp tx ty tz qx qy qz qw"});
  }
  summary["status"] = "ok";
  summary["images"] = report.images;
  summary["poses"] = report.poses;
  summary["truth_poses"] = report.truth_poses;
  summary["initialization"]["initialized_at"] =
      report.initialized_at_ns ? runtime::format_stamp(*report.initialized_at_ns) : "";
  summary["sensors"] = counts_json(executed.counts);
  summary["perception"] = {{"input", report.perception_input},
                           {"frames", report.perception_frames},
                           {"mean_points", report.mean_points},
                           {"label_images", report.label_images},
                           {"truth_label_images", samples.truth_written()}};
  if (executed.first_stamp_ns && executed.last_stamp_ns) {
    summary["data_span"] = {{"first", runtime::format_stamp(*executed.first_stamp_ns)},
                            {"last", runtime::format_stamp(*executed.last_stamp_ns)}};
  }
  run.write_json("summary.json", summary);

  report.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  execution["wall_time_s"] = report.wall_time_s;
  execution["threads"] = options.threads;
  execution["mode"] = options.real_time ? "real_time" : "offline";
  execution["source_library"] = source.library().path();
  execution["fusion_library"] = fusion ? fusion->library().path() : "";
  if (perception) {
    execution["perception"] = perception->timing();
    execution["frontend"] = consumer.frontend_time().json();  // perception and tracking
  }
  if (tracker) {
    execution["tracking"] = consumer.tracking_time().json();  // prediction, matching, keyframes
  }
  if (mapping) {
    execution["mapping"] = mapping->timing();  // per keyframe, and the final optimization
  }
  if (publisher) {
    if (options.dds->linger_s > 0.0) {
      // The thread goes on writing the status at 1 Hz meanwhile.
      spdlog::info("DDS: staying on domain {} for {:.1f} s for late subscribers",
                   publisher->domain_id(), options.dds->linger_s);
      std::this_thread::sleep_for(std::chrono::duration<double>(options.dds->linger_s));
    }
    publisher->close();  // everything pending written
    // Here, not in summary.json: what a subscriber costs depends on the subscriber.
    const dds::PublisherCounts c = publisher->counts();
    execution["dds"] = {{"domain_id", publisher->domain_id()},
                        {"frames", c.frames},
                        {"published", c.published},
                        {"dropped", c.dropped},
                        {"refused", c.refused},
                        {"max_enqueue_ms", static_cast<double>(c.max_enqueue_ns) * 1e-6}};
  }
  report.timing = std::move(execution);
  return report;
}

}  // namespace avm::pipeline
