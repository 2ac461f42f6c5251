// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/dataset/dataset_writer.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "framework/dataset/dataset_layout.h"
#include "framework/dataset/output_folder.h"
#include "framework/io/png_file.h"
#include "framework/io/tum_trajectory.h"

namespace avm::dataset {
namespace {

namespace fs = std::filesystem;
using runtime::Sensor;

constexpr const char* kMarkerText =
    "This dataset is incomplete: its writer has not finished (dataset.yaml is written last). "
    "See docs/dataset.md.\n";

void append_int(int64_t value, std::string* out) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out->append(buffer, result.ptr);
}

// Shortest round-trip form (std::to_chars), e.g. 0.1 → "0.1", 1e-300 → "1e-300".
void append_double(double value, std::string* out) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out->append(buffer, result.ptr);
}

// A YAML double-quoted scalar.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out.push_back('\\');
    }
    out.push_back(c);
  }
  return out + "\"";
}

io::StampedPose to_stamped_pose(const avm_stamped_pose& p) {
  io::StampedPose out;
  out.stamp_ns = p.stamp_ns;
  out.p_ref_body = {p.pose.translation[0], p.pose.translation[1], p.pose.translation[2]};
  // Eigen's (w, x, y, z) constructor keeps the values bit-exact (no normalization).
  out.q_ref_body = Eigen::Quaterniond(p.pose.rotation_xyzw[3], p.pose.rotation_xyzw[0],
                                      p.pose.rotation_xyzw[1], p.pose.rotation_xyzw[2]);
  return out;
}

void check_truth_path(const std::string& relative) {
  const fs::path p(relative);
  bool climbs = false;
  for (const auto& part : p) {
    climbs = climbs || part == "..";
  }
  if (relative.empty() || p.is_absolute() || climbs) {
    throw std::runtime_error("truth file '" + relative +
                             "': must be a relative path inside truth/");
  }
  const std::string first = p.begin()->string();
  if (relative == "trajectory.tum" || relative == "image_poses.tum" || relative == "bev.csv" ||
      first == "labels" || first == "flare_free" || first == "flare_mask") {
    throw std::runtime_error("truth file '" + relative +
                             "': collides with a file the dataset writer owns");
  }
}

}  // namespace

// One line-oriented output file, written through stdio's buffer.
class DatasetWriter::Csv {
 public:
  Csv(const fs::path& path, const std::string& first_lines, uint64_t* bytes)
      : path_(path), bytes_(bytes) {
    fs::create_directories(path.parent_path());
    file_ = std::fopen(path.c_str(), "wb");
    if (file_ == nullptr) {
      throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
    }
    write(first_lines);
  }
  ~Csv() {
    if (file_ != nullptr) {
      std::fclose(file_);
    }
  }
  Csv(const Csv&) = delete;
  Csv& operator=(const Csv&) = delete;

  void write(const std::string& text) {
    if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) {
      throw std::runtime_error("cannot write " + path_.string() + ": " + std::strerror(errno));
    }
    *bytes_ += text.size();
  }
  void close() {
    const int status = std::fclose(file_);
    file_ = nullptr;
    if (status != 0) {
      throw std::runtime_error("cannot write " + path_.string() + ": " + std::strerror(errno));
    }
  }

 private:
  fs::path path_;
  uint64_t* bytes_;
  std::FILE* file_ = nullptr;
};

DatasetWriter::DatasetWriter(fs::path dir, DatasetHeader header,
                             const DatasetWriterOptions& options)
    : dir_(std::move(dir)), header_(std::move(header)) {
  prepare_output_folder(dir_, options.replace_previous);
  write_text(kIncompleteMarker, kMarkerText);
}

DatasetWriter::~DatasetWriter() = default;

DatasetWriter::Csv& DatasetWriter::csv(Sensor sensor) {
  std::unique_ptr<Csv>& slot = csv_[runtime::sensor_index(sensor)];
  if (slot) {
    return *slot;
  }
  std::string file, first;
  switch (sensor) {
    case Sensor::kImu:
      file = kImuFile;
      first = std::string(kImuHeader) + "\n";
      break;
    case Sensor::kWheels:
      file = kWheelsFile;
      first = std::string(kWheelsHeader) + "\n";
      break;
    case Sensor::kCameras:
      file = kCamerasFile;
      first = kStampHeader;
      for (const auto& name : header_.cameras) {
        first += "," + name + "_stamp_ns";
      }
      first += "\n";
      break;
    case Sensor::kBev:
      file = kBevFile;
      first = std::string(kStampHeader) + "\n";
      break;
    case Sensor::kGroundTruth:
      file = kTrajectoryFile;
      first =
          "# T_world_base ground truth, every pose the source gave (docs/dataset.md)\n"
          "# stamp tx ty tz qx qy qz qw\n";
      break;
    case Sensor::kTruthImages:
      file = kTruthBevFile;
      first = std::string(kStampHeader) + "\n";
      break;
  }
  slot = std::make_unique<Csv>(dir_ / file, first, &bytes_written_);
  return *slot;
}

void DatasetWriter::write(const runtime::SensorEvent& event) {
  if (finished_) {
    throw std::runtime_error("dataset writer: write() after finish()");
  }
  const int index = runtime::sensor_index(event.sensor);
  const char* name = runtime::sensor_name(event.sensor);
  if (last_stamp_ns_[index] && event.stamp_ns <= *last_stamp_ns_[index]) {
    throw std::runtime_error(
        std::string("dataset writer: ") + name + " stamp " + runtime::format_stamp(event.stamp_ns) +
        " s is not after the previous " + runtime::format_stamp(*last_stamp_ns_[index]) + " s");
  }
  line_.clear();
  append_int(event.stamp_ns, &line_);
  switch (event.sensor) {
    case Sensor::kImu:
      for (const double v : event.imu.gyro) {
        line_.push_back(',');
        append_double(v, &line_);
      }
      for (const double v : event.imu.accel) {
        line_.push_back(',');
        append_double(v, &line_);
      }
      break;
    case Sensor::kWheels:
      for (const int64_t t : event.wheels.ticks) {
        line_.push_back(',');
        append_int(t, &line_);
      }
      line_.push_back(',');
      append_int(event.wheels.valid_mask, &line_);
      break;
    case Sensor::kCameras:
      if (event.images.size() != header_.cameras.size()) {
        throw std::runtime_error("dataset writer: camera set at " +
                                 runtime::format_stamp(event.stamp_ns) + " s has " +
                                 std::to_string(event.images.size()) + " images; the rig has " +
                                 std::to_string(header_.cameras.size()) + " cameras");
      }
      for (size_t k = 0; k < event.images.size(); ++k) {
        if (event.images[k].format() == AVM_PIXEL_LABEL8) {
          throw std::runtime_error("dataset writer: camera " + header_.cameras[k] +
                                   " image is LABEL8; cameras are BGR8 or GRAY8");
        }
        write_png(std::string(kCamerasDir) + "/" + header_.cameras[k], event.stamp_ns,
                  event.images[k]);
        line_.push_back(',');
        append_int(event.images[k].stamp_ns(), &line_);
      }
      break;
    case Sensor::kBev:
      write_png(kBevDir, event.stamp_ns, event.images.at(0));
      break;
    case Sensor::kGroundTruth:
      line_ = io::format_tum_line(to_stamped_pose(event.ground_truth));
      line_.pop_back();  // the '\n' comes below
      write_truth_pose(event.ground_truth);
      break;
    case Sensor::kTruthImages:
      write_png(kLabelsDir, event.stamp_ns, event.images.at(AVM_TRUTH_LABELS));
      write_png(kFlareFreeDir, event.stamp_ns, event.images.at(AVM_TRUTH_FLARE_FREE_BEV));
      write_png(kFlareMaskDir, event.stamp_ns, event.images.at(AVM_TRUTH_FLARE_MASK));
      break;
  }
  line_.push_back('\n');
  csv(event.sensor).write(line_);
  if ((event.sensor == Sensor::kCameras || event.sensor == Sensor::kBev) &&
      (unmatched_image_stamps_.empty() || unmatched_image_stamps_.back() != event.stamp_ns)) {
    unmatched_image_stamps_.push_back(event.stamp_ns);
  }
  last_stamp_ns_[index] = event.stamp_ns;
  ++counts_.per_sensor[index];
  counts_.start_ns =
      counts_.start_ns ? std::min(*counts_.start_ns, event.stamp_ns) : event.stamp_ns;
  counts_.end_ns = counts_.end_ns ? std::max(*counts_.end_ns, event.stamp_ns) : event.stamp_ns;
}

void DatasetWriter::write_truth_pose(const avm_stamped_pose& pose) {
  while (!unmatched_image_stamps_.empty() && unmatched_image_stamps_.front() < pose.stamp_ns) {
    unmatched_image_stamps_.pop_front();
    ++images_without_truth_;
  }
  if (unmatched_image_stamps_.empty() || unmatched_image_stamps_.front() != pose.stamp_ns) {
    return;
  }
  unmatched_image_stamps_.pop_front();
  if (!image_poses_) {
    image_poses_ = std::make_unique<Csv>(
        dir_ / kImagePosesFile,
        "# T_world_base ground truth at the image stamps (camera sets, BEV frames)\n"
        "# stamp tx ty tz qx qy qz qw\n",
        &bytes_written_);
  }
  image_poses_->write(io::format_tum_line(to_stamped_pose(pose)));
}

void DatasetWriter::write_png(const std::string& relative_dir, int64_t stamp_ns,
                              const sdk::Image& image) {
  io::encode_png(image.view(), &png_);
  const fs::path folder = dir_ / relative_dir;
  fs::create_directories(folder);
  std::string name;
  append_int(stamp_ns, &name);
  io::write_file(folder / (name + ".png"), png_.data(), png_.size());
  bytes_written_ += png_.size();
}

void DatasetWriter::write_text(const std::string& relative, const std::string& text) {
  const fs::path path = dir_ / relative;
  fs::create_directories(path.parent_path());
  io::write_file(path, reinterpret_cast<const uint8_t*>(text.data()), text.size());
  bytes_written_ += text.size();
}

void DatasetWriter::write_extra(const std::string& relative, const std::vector<uint8_t>& bytes) {
  const fs::path path = dir_ / relative;
  fs::create_directories(path.parent_path());
  io::write_file(path, bytes.data(), bytes.size());
  bytes_written_ += bytes.size();
}

std::string DatasetWriter::manifest(const std::vector<TruthFile>& truth_files) const {
  std::string out = "# An avm-slam dataset; the layout is specified in docs/dataset.md.\n";
  out += std::string("format: ") + kFormatName + "\n";
  out += "format_version: " + std::to_string(kFormatVersion) + "\n";
  out += "name: " + quoted(header_.name) + "\n";
  out += "generator: " + quoted(header_.generator) + "\n";
  out += "seed: " + std::to_string(header_.seed) + "\n";
  out += "source: {plugin: " + quoted(header_.source_plugin) +
         ", version: " + quoted(header_.source_version) + "}\n";
  std::string cameras, sensors, counts;
  for (const auto& c : header_.cameras) {
    cameras += (cameras.empty() ? "" : ", ") + quoted(c);
  }
  for (const Sensor s : runtime::kSensorOrder) {
    const int64_t n = counts_[s];
    counts += std::string(counts.empty() ? "" : ", ") + runtime::sensor_name(s) + ": " +
              std::to_string(n);
    if (n > 0) {
      sensors += std::string(sensors.empty() ? "" : ", ") + runtime::sensor_name(s);
    }
  }
  out += "cameras: [" + cameras + "]\n";
  out += "sensors: [" + sensors + "]\n";
  out += "counts: {" + counts + "}\n";
  out += "start_ns: " + std::to_string(counts_.start_ns.value_or(0)) + "\n";
  out += "end_ns: " + std::to_string(counts_.end_ns.value_or(0)) + "\n";
  std::string files;
  for (const auto& f : truth_files) {
    files += (files.empty() ? "" : ", ") + quoted(f.relative_path);
  }
  out += "truth_files: [" + files + "]\n";
  return out;
}

void DatasetWriter::finish(const std::string& rig_yaml, const std::vector<TruthFile>& truth_files) {
  for (const auto& f : truth_files) {
    check_truth_path(f.relative_path);
  }
  images_without_truth_ += static_cast<int64_t>(unmatched_image_stamps_.size());
  unmatched_image_stamps_.clear();
  for (auto& c : csv_) {
    if (c) {
      c->close();
    }
  }
  if (image_poses_) {
    image_poses_->close();
  }
  write_text(kRigFile, rig_yaml);
  for (const auto& f : truth_files) {
    write_text("truth/" + f.relative_path, f.bytes);
  }
  write_text(kManifestFile, manifest(truth_files));
  fs::remove(dir_ / kIncompleteMarker);
  bytes_written_ -= std::strlen(kMarkerText);
  finished_ = true;
}

}  // namespace avm::dataset
