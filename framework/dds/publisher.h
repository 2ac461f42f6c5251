// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The kernel's DDS publisher (docs/dds.md): the pipeline hands it frames, status and maps; a
// dedicated thread writes them. The pipeline never waits on DDS:
//   - publish_frame() validates the sample (refused ones are counted, never written), then
//     appends it to a bounded queue; when the queue is full the oldest frame is dropped and
//     counted. Only a short mutex guards the queue; dds_write() runs on the thread.
//   - publish_status() and publish_map() replace the pending value (a queue of one: an
//     unwritten older value is dropped and counted).
// The thread writes each frame as pose, odometry and tf; status when it changed
// (same_state()) and otherwise every status_period_s; the map whenever a new one is pending.
// A reliable write that flow control holds (a stopped subscriber) returns after the QoS'
// max blocking time; the sample is counted as dropped.
//
// wait_for_subscribers() is the one blocking call, for before the run: replays whose consumer
// must see every frame from the first.
#ifndef AVM_FRAMEWORK_DDS_PUBLISHER_H_
#define AVM_FRAMEWORK_DDS_PUBLISHER_H_

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "framework/dds/domain.h"
#include "framework/dds/messages.h"

namespace avm::dds {

struct PublisherOptions {
  DomainOptions domain;
  std::string topic_prefix = "avm_slam";  // topics rt/<prefix>/pose, ...
  bool publish_odom_tf = false;           // odom → base_link on rt/tf too
  double deadline_s = 0.3;                // pose and odometry: about three frame periods
  int queue_capacity = 64;                // frames waiting for the thread
  double status_period_s = 1.0;
  int history_depth = 100;                // keep-last depth of pose, odometry and tf writers
};

struct PublisherCounts {
  uint64_t published = 0;  // samples written, all topics
  uint64_t dropped = 0;    // dropped from the queue, superseded, or timed out in a write
  uint64_t refused = 0;    // invalid (NaN, non-unit quaternion)
  uint64_t frames = 0;     // frames accepted by publish_frame()
  int64_t max_enqueue_ns = 0;  // the longest publish_frame() / publish_status() call
};

class Publisher {
 public:
  // Throws std::invalid_argument for a bad prefix or options, std::runtime_error when DDS
  // refuses an entity (naming it).
  explicit Publisher(const PublisherOptions& options);
  ~Publisher();  // close()
  Publisher(const Publisher&) = delete;
  Publisher& operator=(const Publisher&) = delete;

  // Blocks until `count` readers match the pose topic, or `timeout_s` passes; returns the
  // count matched.
  int wait_for_subscribers(int count, double timeout_s);

  void publish_frame(const FrameSample& frame);
  void publish_status(const StatusSample& status);
  void publish_map(MapCloud map);

  // Writes what is pending, stops the thread; the participant stays (transient-local status
  // and map remain available to late joiners) until destruction. Idempotent.
  void close();

  PublisherCounts counts() const;
  int domain_id() const { return participant_.domain_id(); }
  const std::string& prefix() const { return prefix_; }

 private:
  void run();
  void write_frame(const FrameSample& frame);
  void write_status(StatusSample status);
  void write_map(const MapCloud& map);
  void count_write(dds_return_t rc, const char* topic);
  void note_enqueue(std::chrono::steady_clock::time_point start);

  PublisherOptions options_;
  std::string prefix_;
  Participant participant_;
  dds_entity_t writers_[5] = {0, 0, 0, 0, 0};  // by Topic

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<FrameSample> frames_;
  std::optional<StatusSample> pending_status_;
  std::optional<MapCloud> pending_map_;
  bool stopping_ = false;
  bool closed_ = false;
  PublisherCounts counts_;
  std::thread thread_;

  // The thread's own.
  std::optional<StatusSample> last_status_;
  std::chrono::steady_clock::time_point last_status_time_;
};

}  // namespace avm::dds

#endif  // AVM_FRAMEWORK_DDS_PUBLISHER_H_
