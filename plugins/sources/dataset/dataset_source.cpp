// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `dataset` source plugin: streams a dataset folder (docs/dataset.md, format_version 1)
// as sensor events, every file merged in time order (equal stamps in the kernel's fixed order
// imu, wheels, cameras, bev, ground_truth, truth_images). Lazy: one row per file is held and
// an event's images are decoded when next() returns it. The folder is checked at create
// (dataset.yaml, rig.yaml, every listed file's header, the truth files); a bad row or image is
// an error when next() reaches it (csv_file.h, png_image.h), never a crash. A stamp not after
// the previous one of its file is logged as a warning naming file:line and still emitted, so
// the runtime's policy decides (dropped and counted; fatal with runtime.strict).
#include <algorithm>
#include <array>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"
#include "plugins/sources/dataset/csv_file.h"
#include "plugins/sources/dataset/dataset_manifest.h"
#include "plugins/sources/dataset/png_image.h"

namespace avm::dataset_source {
namespace {

enum Stream { kImu = 0, kWheels, kCameras, kBev, kGroundTruth, kTruthImages, kStreamCount };

constexpr std::array<uint32_t, kStreamCount> kKinds = {
    AVM_SENSOR_IMU, AVM_SENSOR_WHEELS,       AVM_SENSOR_CAMERAS,
    AVM_SENSOR_BEV, AVM_SENSOR_GROUND_TRUTH, AVM_SENSOR_TRUTH_IMAGES};

// One file's cursor: its current row and the stamp of the row before.
struct Cursor {
  std::unique_ptr<CsvFile> file;
  bool has_row = false;
  int64_t stamp_ns = 0;
  std::optional<int64_t> previous_ns;
  int previous_line = 0;
};

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw sdk::invalid_argument(path + ": missing (dataset.yaml lists it in truth_files)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::string& checked_dir(const std::string& dir) {
  if (dir.empty()) {
    throw sdk::invalid_argument("path: required: the dataset folder (it holds dataset.yaml)");
  }
  return dir;
}

class DatasetSource final : public sdk::SourcePlugin {
 public:
  explicit DatasetSource(const sdk::PluginContext& context)
      : SourcePlugin(context),
        dir_(params().get_string("path")),
        truth_(params().get_bool("truth")),
        max_frames_(params().get_int("max_frames")),
        manifest_(read_manifest(checked_dir(dir_))) {
    const auto& s = manifest_.sensors;
    frame_stream_ = s[kCameras] ? kCameras : kBev;
    std::vector<std::string> camera_columns = {"stamp_ns"};
    for (const auto& name : manifest_.cameras) {
      camera_columns.push_back(name + "_stamp_ns");
    }
    open(kImu, "imu.csv",
         {"stamp_ns", "gyro_x", "gyro_y", "gyro_z", "accel_x", "accel_y", "accel_z"});
    open(kWheels, "wheels.csv",
         {"stamp_ns", "ticks_fl", "ticks_fr", "ticks_rl", "ticks_rr", "valid_mask"});
    open(kCameras, "cameras.csv", camera_columns);
    open(kBev, "bev.csv", {"stamp_ns"});
    if (truth_) {
      open(kGroundTruth, "truth/trajectory.tum",
           {"stamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"}, LineFormat::kTum);
      open(kTruthImages, "truth/bev.csv", {"stamp_ns"});
      for (const auto& f : manifest_.truth_files) {
        truth_files_.push_back({f, read_bytes(dir_ + "/truth/" + f)});
      }
    }
    for (int i = 0; i < kStreamCount; ++i) {
      advance(i);
    }
    camera_images_.resize(manifest_.cameras.size());
    camera_views_.resize(manifest_.cameras.size());
  }

  static sdk::PluginInfo info() {
    using sdk::ParamSpec;
    return {"dataset",
            "1.0.0",
            "reads a dataset folder (docs/dataset.md) written by avm-slam simulate or converted",
            {ParamSpec::Path("path", "", "the dataset folder (holds dataset.yaml)"),
             ParamSpec::Bool("truth", true, "also stream ground truth and truth images"),
             ParamSpec::Int("max_frames", 0, "",
                            "stop after this many image frames, other sensors up to the last "
                            "one's stamp (0 = all)")
                 .range(0, 1'000'000'000)}};
  }

  uint32_t provided_sensors() const override {
    uint32_t mask = 0;
    for (int i = 0; i < kStreamCount; ++i) {
      mask |= cursors_[i].file ? kKinds[i] : 0;
    }
    return mask;
  }

  const std::string& rig_yaml() const override { return manifest_.rig_yaml; }
  const std::vector<TruthFile>& truth_files() const override { return truth_files_; }

  avm_source_info source_info() const override {
    const auto count = [this](int i) -> int64_t {
      return cursors_[i].file ? manifest_.counts[i] : 0;
    };
    avm_source_info info{manifest_.start_ns, manifest_.end_ns, count(kCameras),    count(kBev),
                         count(kImu),        count(kWheels),   count(kGroundTruth)};
    const int64_t frames = count(frame_stream_);
    if (max_frames_ > 0 && (frames < 0 || frames > max_frames_)) {
      // Cut: the frame count is known, the rest only roughly; say so with -1.
      info = {manifest_.start_ns, -1, -1, -1, -1, -1, -1};
      (frame_stream_ == kCameras ? info.camera_frames : info.bev_frames) = max_frames_;
      if (frame_stream_ == kCameras && cursors_[kBev].file) {
        info.bev_frames = -1;
      }
    }
    return info;
  }

  bool next(avm_source_event* event) override {
    *event = avm_source_event{};
    int chosen = -1;
    for (int i = 0; i < kStreamCount; ++i) {
      const Cursor& c = cursors_[i];
      if (!c.has_row || (cut_ns_ && c.stamp_ns > *cut_ns_) || (cut_ns_ && i == frame_stream_)) {
        continue;
      }
      if (chosen < 0 || c.stamp_ns < cursors_[chosen].stamp_ns) {
        chosen = i;
      }
    }
    if (chosen < 0) {
      return false;
    }
    Cursor& c = cursors_[chosen];
    event->kind = kKinds[chosen];
    event->stamp_ns = c.stamp_ns;
    fill(chosen, event);
    if (chosen == frame_stream_ && max_frames_ > 0 && ++frames_ == max_frames_) {
      cut_ns_ = c.stamp_ns;
    }
    advance(chosen);
    return true;
  }

 private:
  void open(int stream, const std::string& relative, std::vector<std::string> columns,
            LineFormat format = LineFormat::kCsv) {
    if (!manifest_.sensors[stream]) {
      return;
    }
    cursors_[stream].file =
        std::make_unique<CsvFile>(dir_ + "/" + relative, std::move(columns), format);
  }

  // Moves the cursor to the file's next row and warns about a stamp that does not increase.
  void advance(int stream) {
    Cursor& c = cursors_[stream];
    if (!c.file) {
      return;
    }
    if (c.has_row) {
      c.previous_ns = c.stamp_ns;
      c.previous_line = c.file->line();
    }
    c.has_row = c.file->next();
    if (!c.has_row) {
      return;
    }
    c.stamp_ns = stream == kGroundTruth ? c.file->seconds_as_ns(0) : c.file->integer(0);
    if (c.previous_ns && c.stamp_ns <= *c.previous_ns) {
      host().warn(c.file->where() + ": stamp " + std::to_string(c.stamp_ns) +
                  " ns is not after the previous " + std::to_string(*c.previous_ns) + " ns (line " +
                  std::to_string(c.previous_line) +
                  "); emitted as is for the runtime to drop (or fail with runtime.strict)");
    }
  }

  std::string image_path(const std::string& folder, int64_t stamp_ns) const {
    return dir_ + "/" + folder + "/" + std::to_string(stamp_ns) + ".png";
  }

  void fill(int stream, avm_source_event* event) {
    const CsvFile& f = *cursors_[stream].file;
    const int64_t stamp_ns = event->stamp_ns;
    switch (stream) {
      case kImu:
        imu_ = avm_imu_sample{
            stamp_ns, {f.real(1), f.real(2), f.real(3)}, {f.real(4), f.real(5), f.real(6)}};
        event->imu = &imu_;
        break;
      case kWheels: {
        wheels_ =
            avm_wheel_sample{stamp_ns, {f.integer(1), f.integer(2), f.integer(3), f.integer(4)}, 0};
        const int64_t mask = f.integer(5);
        if (mask < 0 || mask > 0xF) {
          throw sdk::invalid_argument(f.where() + ": field 'valid_mask': expected 0..15, got " +
                                      std::to_string(mask));
        }
        wheels_.valid_mask = static_cast<uint32_t>(mask);
        event->wheels = &wheels_;
        break;
      }
      case kCameras:
        for (size_t k = 0; k < camera_images_.size(); ++k) {
          const RigCamera& cam = manifest_.rig_cameras[k];
          camera_images_[k].set_stamp_ns(f.integer(k + 1));
          read_png(image_path("cameras/" + cam.name, stamp_ns), f.where(),
                   {"camera " + cam.name, cam.width, cam.height, true, true, AVM_PIXEL_GRAY8},
                   &buffer_, &camera_images_[k]);
          camera_views_[k] = camera_images_[k].view();
        }
        event->images = camera_views_.data();
        event->image_count = camera_views_.size();
        break;
      case kBev:
        bev_.set_stamp_ns(stamp_ns);
        read_png(image_path("bev", stamp_ns), f.where(), bev_expectation("bev", true), &buffer_,
                 &bev_);
        bev_view_ = bev_.view();
        event->images = &bev_view_;
        event->image_count = 1;
        break;
      case kGroundTruth:
        pose_ = avm_stamped_pose{};
        pose_.stamp_ns = stamp_ns;
        for (int i = 0; i < 3; ++i) {
          pose_.pose.translation[i] = f.real(1 + i);
        }
        for (int i = 0; i < 4; ++i) {
          pose_.pose.rotation_xyzw[i] = f.real(4 + i);
        }
        event->ground_truth = &pose_;
        break;
      case kTruthImages: {
        const char* folders[3] = {"truth/labels", "truth/flare_free", "truth/flare_mask"};
        const ImageExpectation expect[3] = {{"truth labels", manifest_.bev_width,
                                             manifest_.bev_height, false, true, AVM_PIXEL_LABEL8},
                                            bev_expectation("truth flare-free BEV", true),
                                            {"truth flare mask", manifest_.bev_width,
                                             manifest_.bev_height, false, true, AVM_PIXEL_GRAY8}};
        for (int i = 0; i < 3; ++i) {
          truth_images_[i].set_stamp_ns(stamp_ns);
          read_png(image_path(folders[i], stamp_ns), f.where(), expect[i], &buffer_,
                   &truth_images_[i]);
          truth_views_[i] = truth_images_[i].view();
        }
        event->images = truth_views_.data();
        event->image_count = truth_views_.size();
        break;
      }
      default:
        break;
    }
  }

  ImageExpectation bev_expectation(const std::string& what, bool bgr) const {
    return {what, manifest_.bev_width, manifest_.bev_height, bgr, !bgr, AVM_PIXEL_GRAY8};
  }

  std::string dir_;
  bool truth_;
  int64_t max_frames_;
  DatasetManifest manifest_;
  int frame_stream_ = kCameras;
  std::array<Cursor, kStreamCount> cursors_;
  std::vector<TruthFile> truth_files_;
  int64_t frames_ = 0;
  std::optional<int64_t> cut_ns_;
  // The current event's payload; valid until the next call (abi.h "Ownership").
  avm_imu_sample imu_{};
  avm_wheel_sample wheels_{};
  avm_stamped_pose pose_{};
  std::vector<sdk::Image> camera_images_;
  std::vector<avm_image_view> camera_views_;
  sdk::Image bev_;
  avm_image_view bev_view_{};
  std::array<sdk::Image, 3> truth_images_;
  std::array<avm_image_view, 3> truth_views_{};
  std::vector<uint8_t> buffer_;
};

}  // namespace
}  // namespace avm::dataset_source

AVM_REGISTER_PLUGIN(avm::dataset_source::DatasetSource)
