// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// DatasetWriter: streams a source's events into a dataset folder (format_version 1,
// docs/dataset.md) without holding more than one event: each CSV row and PNG is written as its
// event arrives.
//
// Input contract: events in dispatch order, as the runtime's executors hand them out (each
// sensor's stamps strictly increasing; at equal stamps cameras/bev before ground truth), so
// that the ground-truth pose at an image stamp goes to truth/image_poses.tum as it arrives. A
// camera set holds one image per DatasetHeader::cameras entry, in that order.
//
// Files: CSV integers in decimal, doubles in the shortest form that reads back to the same
// double (std::to_chars), so write → read is bit-exact; TUM stamps by integer formatting;
// PNGs with fixed encoder parameters (png_file.h). Nothing holds a wall-clock value: the same
// events give the same bytes. The folder is prepared by prepare_output_folder (a previous
// dataset is replaced only with `replace_previous`); dataset.incomplete marks it until
// finish() has written dataset.yaml, the last file.
//
// Errors are std::runtime_error naming the file or the event (a stamp not after the previous
// one of its sensor, a camera set of the wrong size, a write failure such as a full disk).
// Thread-safety: none; one thread writes.
#ifndef AVM_FRAMEWORK_DATASET_DATASET_WRITER_H_
#define AVM_FRAMEWORK_DATASET_DATASET_WRITER_H_

#include <cstdint>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/runtime/sensor_event.h"

namespace avm::dataset {

// dataset.yaml's descriptive keys.
struct DatasetHeader {
  std::string name = "dataset";
  std::string generator;  // "avm-slam simulate <version> (git <sha>)"; never a date
  int64_t seed = 0;
  std::string source_plugin;
  std::string source_version;
  std::vector<std::string> cameras;  // rig order; the images of each camera set
};

struct DatasetWriterOptions {
  bool replace_previous = false;  // empty a previous dataset in the folder instead of refusing
};

// Events written per sensor, and the span of their stamps.
struct DatasetCounts {
  std::array<int64_t, runtime::kSensorCount> per_sensor{};
  std::optional<int64_t> start_ns;
  std::optional<int64_t> end_ns;

  int64_t operator[](runtime::Sensor s) const { return per_sensor[runtime::sensor_index(s)]; }
};

// A static file under truth/, verbatim.
struct TruthFile {
  std::string relative_path;  // relative, no "..", e.g. "vector_map.json"
  std::string bytes;
};

class DatasetWriter {
 public:
  // Prepares `dir` (output_folder.h) and writes the marker. Throws std::runtime_error.
  DatasetWriter(std::filesystem::path dir, DatasetHeader header,
                const DatasetWriterOptions& options = {});
  ~DatasetWriter();
  DatasetWriter(const DatasetWriter&) = delete;
  DatasetWriter& operator=(const DatasetWriter&) = delete;

  void write(const runtime::SensorEvent& event);

  // An extra file at the folder's top level or below (preview.png), written before finish().
  void write_extra(const std::string& relative, const std::vector<uint8_t>& bytes);

  // Writes rig.yaml (verbatim), the truth files, the trajectories and dataset.yaml (last), then
  // removes the marker. Throws std::runtime_error for a truth file path that is absolute,
  // climbs out of truth/ or collides with a file the writer owns.
  void finish(const std::string& rig_yaml, const std::vector<TruthFile>& truth_files);

  const DatasetCounts& counts() const { return counts_; }
  // Bytes of every file written so far.
  uint64_t bytes_written() const { return bytes_written_; }
  // Image stamps for which no ground-truth pose came (after finish()).
  int64_t images_without_truth() const { return images_without_truth_; }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  class Csv;
  Csv& csv(runtime::Sensor sensor);
  void write_png(const std::string& relative_dir, int64_t stamp_ns, const sdk::Image& image);
  void write_text(const std::string& relative, const std::string& text);
  void write_truth_pose(const avm_stamped_pose& pose);
  std::string manifest(const std::vector<TruthFile>& truth_files) const;

  std::filesystem::path dir_;
  DatasetHeader header_;
  DatasetCounts counts_;
  std::array<std::optional<int64_t>, runtime::kSensorCount> last_stamp_ns_{};
  std::array<std::unique_ptr<Csv>, runtime::kSensorCount> csv_;  // ground truth: TUM files
  std::unique_ptr<Csv> image_poses_;
  std::deque<int64_t> unmatched_image_stamps_;  // awaiting their ground-truth pose
  int64_t images_without_truth_ = 0;
  uint64_t bytes_written_ = 0;
  std::vector<uint8_t> png_;  // reused encode buffer
  std::string line_;          // reused row buffer
  bool finished_ = false;
};

}  // namespace avm::dataset

#endif  // AVM_FRAMEWORK_DATASET_DATASET_WRITER_H_
