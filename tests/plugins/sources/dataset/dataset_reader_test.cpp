// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The `dataset` source plugin: a dataset written from test_sensor_source reads back as the
// identical event sequence (every byte a consumer sees), with the source's rig and truth files;
// every damage docs/dataset.md lists is reported with its exact message and never crashes; a
// stamp out of order is a warning naming file:line and is dropped and counted by the runtime
// (fatal with strict stamps).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"
#include "framework/dataset/dataset_writer.h"
#include "framework/io/png_file.h"
#include "framework/plugin/plugin_registry.h"
#include "framework/runtime/event_source.h"
#include "framework/runtime/offline_executor.h"
#include "tests/framework/runtime/runtime_test_support.h"

namespace avm {
namespace {

namespace fs = std::filesystem;
using runtime::Sensor;
using runtime::SensorEvent;
using ::testing::HasSubstr;

const plugin::PluginRegistry& registry() {
  static const plugin::PluginRegistry r = [] {
    plugin::DiscoveryOptions options;
    options.plugin_dirs = {AVM_PLUGIN_OUTPUT_DIR, std::string(AVM_TEST_PLUGIN_DIR) + "/runtime"};
    options.use_environment = options.use_executable_dir = options.use_install_prefix = false;
    options.probe_in_child = false;
    return plugin::PluginRegistry::discover(options);
  }();
  return r;
}

// Every byte of an event, images of every kind included.
std::string bytes_of(const SensorEvent& e) {
  std::string out = runtime::testing::serialize(e);
  for (const auto& image : e.images) {
    const avm_image_view v = image.view();
    out += std::to_string(v.stamp_ns) + "/" + std::to_string(v.format) + "/" +
           std::to_string(v.width) + "x" + std::to_string(v.height) + ":";
    out.append(reinterpret_cast<const char*>(v.data),
               static_cast<size_t>(v.stride_bytes) * static_cast<size_t>(v.height));
  }
  return out;
}

std::vector<SensorEvent> pull_all(const plugin::PluginInstance& instance) {
  const runtime::EventSource source =
      runtime::sdk_event_source(instance.client<sdk::Source, avm_source_table>());
  std::vector<SensorEvent> events;
  for (SensorEvent e; source(&e);) {
    events.push_back(e);
  }
  return events;
}

sdk::ParamSet source_params() {
  sdk::ParamSet p;
  p.set("duration_s", sdk::ParamValue::Double(0.5));
  p.set("bev", sdk::ParamValue::Bool(true));
  p.set("truth_images", sdk::ParamValue::Bool(true));
  p.set("truth_rate_hz", sdk::ParamValue::Double(40.0));
  p.set("camera_stagger_us", sdk::ParamValue::Double(100.0));
  p.set("rig", sdk::ParamValue::Bool(true));
  p.set("truth_files", sdk::ParamValue::Bool(true));
  return p;
}

struct Written {
  fs::path dir;
  std::vector<SensorEvent> events;
  std::string rig;
  std::vector<dataset::TruthFile> truth;
};

// test_sensor_source (4 cameras, 8×8 GRAY8; BEV 24×20; 0.5 s: 6 frames) → a dataset.
Written write_dataset(const std::string& name) {
  Written w;
  w.dir = fs::path(::testing::TempDir()) / ("avm_reader_" + name);
  fs::remove_all(w.dir);
  const plugin::PluginInstance source =
      registry().create(AVM_FAMILY_SOURCE, "test_sensor_source", source_params());
  const auto client = source.client<sdk::Source, avm_source_table>();
  w.events = pull_all(source);
  w.rig = client.rig_yaml();
  for (const auto& f : client.truth_files()) {
    w.truth.push_back(
        {f.relative_path, std::string(reinterpret_cast<const char*>(f.data), f.size)});
  }
  dataset::DatasetHeader header;
  header.name = name;
  header.source_plugin = "test_sensor_source";
  header.cameras = {"cam0", "cam1", "cam2", "cam3"};
  dataset::DatasetWriter writer(w.dir, header);
  for (const SensorEvent& e : w.events) {
    writer.write(e);
  }
  writer.finish(w.rig, w.truth);
  return w;
}

plugin::PluginInstance open_dataset(const fs::path& dir, bool truth = true) {
  sdk::ParamSet p;
  p.set("path", sdk::ParamValue::Path(dir.string()));
  p.set("truth", sdk::ParamValue::Bool(truth));
  return registry().create(AVM_FAMILY_SOURCE, "dataset", p);
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

// Replaces the first occurrence of `from` in the file.
void edit(const fs::path& path, const std::string& from, const std::string& to) {
  std::string text = slurp(path);
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  spit(path, text.replace(at, from.size(), to));
}

// What reading the whole dataset throws (creating or streaming), "" when nothing.
std::string read_error(const fs::path& dir) {
  try {
    const plugin::PluginInstance instance = open_dataset(dir);
    pull_all(instance);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(DatasetReader, RoundTripGivesTheIdenticalEventsRigAndTruthFiles) {
  const Written w = write_dataset("round_trip");
  const plugin::PluginInstance reader = open_dataset(w.dir);
  const auto client = reader.client<sdk::Source, avm_source_table>();
  EXPECT_EQ(
      client.provided_sensors(),
      static_cast<uint32_t>(AVM_SENSOR_CAMERAS | AVM_SENSOR_IMU | AVM_SENSOR_WHEELS |
                            AVM_SENSOR_GROUND_TRUTH | AVM_SENSOR_BEV | AVM_SENSOR_TRUTH_IMAGES));
  EXPECT_EQ(client.rig_yaml(), w.rig);
  const auto truth = client.truth_files();
  ASSERT_EQ(truth.size(), w.truth.size());
  for (size_t i = 0; i < truth.size(); ++i) {
    EXPECT_EQ(truth[i].relative_path, w.truth[i].relative_path);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(truth[i].data), truth[i].size),
              w.truth[i].bytes);
  }
  const avm_source_info info = client.info();
  EXPECT_EQ(info.camera_frames, 6);
  EXPECT_EQ(info.imu_samples, 101);
  const std::vector<SensorEvent> read = pull_all(reader);
  ASSERT_EQ(read.size(), w.events.size());
  for (size_t i = 0; i < read.size(); ++i) {
    ASSERT_EQ(bytes_of(read[i]), bytes_of(w.events[i]))
        << "event " << i << ": " << runtime::sensor_name(read[i].sensor) << " at "
        << read[i].stamp_ns;
  }
}

TEST(DatasetReader, WithoutTruthAndWithMaxFrames) {
  const Written w = write_dataset("no_truth");
  sdk::ParamSet p;
  p.set("path", sdk::ParamValue::Path(w.dir.string()));
  p.set("truth", sdk::ParamValue::Bool(false));
  p.set("max_frames", sdk::ParamValue::Int(2));
  const plugin::PluginInstance reader = registry().create(AVM_FAMILY_SOURCE, "dataset", p);
  const auto client = reader.client<sdk::Source, avm_source_table>();
  EXPECT_EQ(client.provided_sensors() & (AVM_SENSOR_GROUND_TRUTH | AVM_SENSOR_TRUTH_IMAGES), 0u);
  EXPECT_TRUE(client.truth_files().empty());
  int cameras = 0;
  int64_t last = 0;
  for (const SensorEvent& e : pull_all(reader)) {
    cameras += e.sensor == Sensor::kCameras ? 1 : 0;
    EXPECT_NE(e.sensor, Sensor::kGroundTruth);
    last = e.stamp_ns;
  }
  EXPECT_EQ(cameras, 2);
  EXPECT_EQ(last, 1'100'000'000);  // the second frame's BEV
}

TEST(DatasetReader, RejectsAFileThatIsNotAPng) {
  const Written w = write_dataset("bad_magic");
  const fs::path png = w.dir / "bev/1200000000.png";
  spit(png, "GIF89a, not a PNG at all");
  EXPECT_THAT(read_error(w.dir), HasSubstr(png.string() + ": not a PNG image (bad magic number)"));
}

TEST(DatasetReader, RejectsATruncatedPng) {
  const Written w = write_dataset("truncated");
  const fs::path png = w.dir / "cameras/cam2/1100000000.png";
  const std::string bytes = slurp(png);
  spit(png, bytes.substr(0, bytes.size() / 2));
  EXPECT_THAT(read_error(w.dir), HasSubstr(png.string() + ": truncated or corrupt PNG"));
}

TEST(DatasetReader, RejectsAPngWhoseDataIsCorruptEvenWithItsEnd) {
  const Written w = write_dataset("corrupt");
  const fs::path png = w.dir / "truth/labels/1000000000.png";
  std::string bytes = slurp(png);
  for (size_t i = 40; i < bytes.size() - 12; ++i) {
    bytes[i] = static_cast<char>(0x5A);  // IDAT garbage, IEND kept
  }
  spit(png, bytes);
  EXPECT_THAT(read_error(w.dir), HasSubstr(png.string() + ": truncated or corrupt PNG"));
}

TEST(DatasetReader, RejectsAnImageOfTheWrongSizeOrFormat) {
  const Written w = write_dataset("wrong_size");
  std::vector<uint8_t> png;
  io::encode_png(sdk::Image(9, 8, AVM_PIXEL_GRAY8).view(), &png);
  const fs::path cam = w.dir / "cameras/cam1/1000000000.png";
  io::write_file(cam, png.data(), png.size());
  EXPECT_THAT(read_error(w.dir),
              HasSubstr(cam.string() + ": 9x8 px; the rig says 8x8 for camera cam1"));
  const Written g = write_dataset("wrong_format");
  io::encode_png(sdk::Image(24, 20, AVM_PIXEL_GRAY8).view(), &png);
  const fs::path bev = g.dir / "bev/1000000000.png";
  io::write_file(bev, png.data(), png.size());
  EXPECT_THAT(read_error(g.dir),
              HasSubstr(bev.string() + ": 1 channel; bev images are BGR8 (3 channels)"));
}

TEST(DatasetReader, NamesFileLineColumnAndFieldOfAMalformedRow) {
  const Written w = write_dataset("bad_field");
  edit(w.dir / "wheels.csv", "\n1040000000,", "\n1040000000,abc");
  // Row 4 (line 4): the field ticks_fl starts at column 12.
  EXPECT_THAT(read_error(w.dir), HasSubstr((w.dir / "wheels.csv").string() +
                                           ":4:12: field 'ticks_fl': expected integer, got 'abc"));
  const Written c = write_dataset("bad_columns");
  edit(c.dir / "imu.csv", "\n1010000000,", "\n1010000000,1,");
  EXPECT_THAT(read_error(c.dir),
              HasSubstr((c.dir / "imu.csv").string() +
                        ":4: expected 7 columns (stamp_ns,gyro_x,gyro_y,gyro_z,accel_x,accel_y,"
                        "accel_z), got 8"));
}

TEST(DatasetReader, RejectsAMissingImageAndAMissingRigKey) {
  const Written w = write_dataset("missing_image");
  fs::remove(w.dir / "truth/flare_mask/1300000000.png");
  EXPECT_THAT(read_error(w.dir),
              HasSubstr((w.dir / "truth/flare_mask/1300000000.png").string() +
                        ": missing (listed at " + (w.dir / "truth/bev.csv").string() + ":5)"));
  const Written r = write_dataset("missing_rig_key");
  edit(r.dir / "rig.yaml", "bev:\n", "bev_geometry:\n");
  EXPECT_THAT(read_error(r.dir), HasSubstr((r.dir / "rig.yaml").string() + ": missing key 'bev'"));
  const Written c = write_dataset("missing_rig_camera_key");
  edit(c.dir / "rig.yaml", "    width: 8\n", "");
  EXPECT_THAT(read_error(c.dir), HasSubstr(": cameras[0]: missing key 'width'"));
}

TEST(DatasetReader, RejectsAFolderThatIsNoDataset) {
  const fs::path dir = fs::path(::testing::TempDir()) / "avm_reader_nothing";
  fs::create_directories(dir);
  EXPECT_THAT(read_error(dir), HasSubstr((dir / "dataset.yaml").string() + ": missing"));
  const Written w = write_dataset("newer");
  edit(w.dir / "dataset.yaml", "format_version: 1", "format_version: 2");
  EXPECT_THAT(read_error(w.dir), HasSubstr("format_version 2 is newer than this reader (1)"));
}

// Swaps IMU rows 3 and 4 (stamps 1.010 and 1.015 s): the later row goes first.
Written swapped_imu(const std::string& name) {
  Written w = write_dataset(name);
  const fs::path imu = w.dir / "imu.csv";
  std::istringstream in(slurp(imu));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) {
    lines.push_back(l);
  }
  std::swap(lines[3], lines[4]);
  std::string text;
  for (const auto& l : lines) {
    text += l + "\n";
  }
  spit(imu, text);
  return w;
}

TEST(DatasetReader, AStampOutOfOrderIsWarnedAndDroppedByTheRuntime) {
  const Written w = swapped_imu("non_monotonic");
  const plugin::PluginInstance reader = open_dataset(w.dir);
  runtime::testing::LogCapture log;
  runtime::testing::RecordingConsumer consumer;
  const runtime::RunSummary summary = runtime::OfflineExecutor().run(
      runtime::sdk_event_source(reader.client<sdk::Source, avm_source_table>()), consumer);
  EXPECT_EQ(summary.counts[Sensor::kImu].dropped_not_increasing, 1);
  EXPECT_EQ(summary.counts[Sensor::kImu].dispatched, 100);
  bool warned = false;
  for (const auto& line : log.lines()) {
    warned = warned || line.find((w.dir / "imu.csv").string() +
                                 ":5: stamp 1010000000 ns is not after the previous "
                                 "1015000000 ns (line 4)") != std::string::npos;
  }
  EXPECT_TRUE(warned);
}

TEST(DatasetReader, AStampOutOfOrderIsFatalWithStrictStamps) {
  const Written w = swapped_imu("non_monotonic_strict");
  const plugin::PluginInstance reader = open_dataset(w.dir);
  runtime::testing::RecordingConsumer consumer;
  runtime::ReorderOptions strict;
  strict.strict_stamps = true;
  EXPECT_THROW(
      runtime::OfflineExecutor(strict).run(
          runtime::sdk_event_source(reader.client<sdk::Source, avm_source_table>()), consumer),
      runtime::StampOrderError);
}

}  // namespace
}  // namespace avm
