// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Shared by the runtime tests: hand-made events and streams, a recording consumer, a log
// capture, and the registry of the runtime test plugins (tests/plugins, folder runtime/).
#ifndef AVM_TESTS_FRAMEWORK_RUNTIME_RUNTIME_TEST_SUPPORT_H_
#define AVM_TESTS_FRAMEWORK_RUNTIME_RUNTIME_TEST_SUPPORT_H_

#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "avm/sdk/abi.h"
#include "framework/plugin/plugin_registry.h"
#include "framework/runtime/event_source.h"
#include "framework/runtime/sensor_event.h"

namespace avm::runtime::testing {

inline constexpr int64_t kMs = 1'000'000;
inline constexpr int64_t kS = 1'000'000'000;

// An event of `sensor` at `stamp_ns`; a camera set holds one 2×2 GRAY8 image filled with `tag`.
inline SensorEvent make_event(Sensor sensor, int64_t stamp_ns, uint8_t tag = 0) {
  SensorEvent e;
  e.sensor = sensor;
  e.stamp_ns = stamp_ns;
  e.imu.stamp_ns = e.wheels.stamp_ns = e.ground_truth.stamp_ns = stamp_ns;
  e.imu.gyro[2] = tag;
  e.wheels.ticks[0] = tag;
  if (sensor == Sensor::kCameras) {
    e.images.emplace_back(2, 2, AVM_PIXEL_GRAY8);
    e.images[0].set_stamp_ns(stamp_ns);
    std::memset(e.images[0].data(), tag, 4);
  }
  return e;
}

// Replays `events` in the given order (copies, as a source hands out fresh data).
inline EventSource vector_source(std::vector<SensorEvent> events) {
  auto shared = std::make_shared<std::vector<SensorEvent>>(std::move(events));
  auto next = std::make_shared<size_t>(0);
  return [shared, next](SensorEvent* out) {
    if (*next >= shared->size()) {
      return false;
    }
    *out = (*shared)[(*next)++];
    return true;
  };
}

// Every byte a consumer could observe of an event, for identical-sequence comparisons.
inline std::string serialize(const SensorEvent& e) {
  std::string out;
  const auto put = [&out](const void* p, size_t n) { out.append(static_cast<const char*>(p), n); };
  const int sensor = sensor_index(e.sensor);
  put(&sensor, sizeof sensor);
  put(&e.stamp_ns, sizeof e.stamp_ns);
  switch (e.sensor) {
    case Sensor::kImu:
      put(&e.imu, sizeof e.imu);
      break;
    case Sensor::kWheels:
      put(e.wheels.ticks, sizeof e.wheels.ticks);
      put(&e.wheels.valid_mask, sizeof e.wheels.valid_mask);
      break;
    case Sensor::kGroundTruth:
      put(&e.ground_truth, sizeof e.ground_truth);
      break;
    case Sensor::kCameras:
    case Sensor::kBev:
    case Sensor::kTruthImages:
      for (const auto& image : e.images) {
        const avm_image_view v = image.view();
        put(&v.stamp_ns, sizeof v.stamp_ns);
        put(&v.width, sizeof v.width);
        put(&v.height, sizeof v.height);
        put(v.data, static_cast<size_t>(v.stride_bytes) * static_cast<size_t>(v.height));
      }
      break;
  }
  return out;
}

struct Dispatched {
  Sensor sensor;
  int64_t stamp_ns;
  bool operator==(const Dispatched& o) const {
    return sensor == o.sensor && stamp_ns == o.stamp_ns;
  }
};

inline void PrintTo(const Dispatched& d, std::ostream* os) {
  *os << sensor_name(d.sensor) << "@" << format_stamp(d.stamp_ns);
}

// Records what it is given; `on_event` (optional) runs for each event after recording.
class RecordingConsumer : public EventConsumer {
 public:
  void consume(const SensorEvent& event) override {
    order.push_back({event.sensor, event.stamp_ns});
    bytes.push_back(serialize(event));
    if (on_event) {
      on_event(event);
    }
  }
  std::vector<Dispatched> order;
  std::vector<std::string> bytes;
  std::function<void(const SensorEvent&)> on_event;
};

// Captures spdlog's default logger (message text only) while it lives.
class LogCapture {
 public:
  LogCapture() : previous_(spdlog::default_logger()) {
    auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(stream_);
    sink->set_pattern("%v");
    auto logger = std::make_shared<spdlog::logger>("capture", sink);
    logger->set_level(spdlog::level::debug);
    spdlog::set_default_logger(logger);
  }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;
  ~LogCapture() { spdlog::set_default_logger(previous_); }

  std::vector<std::string> lines() const {
    std::vector<std::string> out;
    std::istringstream in(stream_.str());
    for (std::string line; std::getline(in, line);) {
      out.push_back(line);
    }
    return out;
  }

 private:
  std::ostringstream stream_;
  std::shared_ptr<spdlog::logger> previous_;
};

// The registry of ${AVM_TEST_PLUGIN_DIR}/runtime (test_sensor_source, test_fusion_mode).
inline const plugin::PluginRegistry& runtime_plugins() {
  static const plugin::PluginRegistry registry = [] {
    plugin::DiscoveryOptions options;
    options.plugin_dirs = {std::string(AVM_TEST_PLUGIN_DIR) + "/runtime"};
    options.use_environment = options.use_executable_dir = options.use_install_prefix = false;
    options.probe_in_child = false;
    return plugin::PluginRegistry::discover(options);
  }();
  return registry;
}

}  // namespace avm::runtime::testing

#endif  // AVM_TESTS_FRAMEWORK_RUNTIME_RUNTIME_TEST_SUPPORT_H_
