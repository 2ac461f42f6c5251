// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The pipeline's side of the Mapping module (framework/mapping/mapper.h): turns each keyframe
// of tracking into a MappingKeyframe — the tracking constraint from the previous keyframe
// (relative tracked pose; the matcher's covariance when the keyframe's frame was matched, else
// the fusion mode's pre-integration covariance, the prediction the pose came from) and the
// kinematic constraint (the fusion mode's preintegrate() between the two keyframe stamps) —
// and, at the end, writes the back-end's outputs into the run directory (docs/run-output.md):
//   trajectory_map.tum  every tracked pose in `map`, corrected through its keyframe with the
//                       final estimates (mapping/mapper.h, corrected())
//   map.avmmap          the global map (docs/map-format.md)
//   map.png             its top view (framework/io/map_image.h)
//   loops.csv           with a loop detector: every candidate it tried, with its scores and
//                       the reason it was accepted or rejected (docs/run-output.md)
//   mapping_input.avmkf with `record_input`: every MappingKeyframe in order
//                       (framework/mapping/keyframe_log.h), which `avm-slam map` replays
// A fusion mode without preintegrate() (the SDK default throws UNSUPPORTED) gives no kinematic
// constraints; the run says so once in its log and in summary.json. Nor do keyframe pairs that
// start before the mode reported itself initialized (state(): the `imu` mode initializes at its
// first standstill, after the kernel's gate), since a mode cannot pre-integrate across its own
// start-up.
//
// Asynchronous (real-time mode, `asynchronous`): add() only queues the keyframe; a worker thread
// runs the Mapper — submaps, optimizations, loop detection — in arrival order, so tracking never
// waits on the optimizer. The outputs are those of the synchronous stage (the Mapper sees the
// same keyframes in the same order); finish() drains the queue and joins the worker, and a
// failure on the worker is rethrown by the next add() or finish(). timing() adds "enqueue", the
// caller's time per add(), and summary() the deepest the queue got and how many keyframes
// arrived while the worker was busy with an earlier one.
#ifndef AVM_FRAMEWORK_PIPELINE_MAPPING_STAGE_H_
#define AVM_FRAMEWORK_PIPELINE_MAPPING_STAGE_H_

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>
#include <optional>
#include <string>
#include <vector>

#include "avm/sdk/estimation_families.h"
#include "framework/config/config.h"
#include "framework/frontend/stage_timer.h"
#include "framework/frontend/tracker.h"
#include "framework/io/run_directory.h"
#include "framework/io/stamped_pose.h"
#include "framework/mapping/keyframe_log.h"
#include "framework/mapping/mapper.h"

namespace avm::pipeline {

class MappingStage {
 public:
  // Throws sdk::Error (invalid argument) for options the back-end does not support (se3) or
  // invalid values, naming the key.
  // `detector` (may be null) is borrowed, its matcher already set. `fusion` may be null when
  // the keyframes come whole through add() (a replay).
  MappingStage(const config::BackendOptions& options, std::vector<config::SemanticClass> classes,
               const sdk::FusionMode* fusion, sdk::LoopDetector* detector,
               bool record_input = false, bool asynchronous = false);
  ~MappingStage();
  MappingStage(const MappingStage&) = delete;
  MappingStage& operator=(const MappingStage&) = delete;

  // A new keyframe `keyframe` made from tracked frame `frame`: builds its constraints, then
  // add().
  void on_keyframe(const frontend::TrackedFrame& frame, const frontend::Keyframe& keyframe);
  // A keyframe with its constraints, as on_keyframe() builds it or a log holds it. A
  // kinematic constraint is used only when backend.kinematic_constraints is on.
  void add(const mapping::MappingKeyframe& keyframe);
  // End of data: the last submap and optimization, then the outputs above; `tracked` is
  // trajectory.tum's content.
  void finish(const std::vector<io::StampedPose>& tracked, const io::RunDirectory& run);

  // Called with the Mapper after each keyframe it took and after finish()'s last optimization,
  // on the thread that runs the Mapper (the worker, asynchronous): the live outputs
  // (live_outputs.h) read the map there. `stamp_ns`: the keyframe's, or the last tracked
  // pose's. Set before the first add().
  using Observer = std::function<void(const mapping::Mapper& mapper, int64_t stamp_ns)>;
  void set_observer(Observer observer) { observer_ = std::move(observer); }

  // summary.json's "mapping" and timing.json's "mapping" (after finish()).
  nlohmann::json summary() const;
  nlohmann::json timing() const;

 private:
  std::optional<mapping::RelativeConstraint> kinematic(int64_t from_ns, int64_t to_ns,
                                                       Eigen::Matrix3d* covariance);

  mapping::Mapper mapper_;
  std::vector<config::SemanticClass> classes_;
  const sdk::FusionMode* fusion_;
  void write_loop_report(const io::RunDirectory& run) const;

  Observer observer_;
  bool kinematic_enabled_ = true;  // backend.kinematic_constraints
  bool loop_detection_ = false;
  std::optional<mapping::KeyframeLogWriter> input_log_;  // with record_input

  // Asynchronous mode: keyframes wait in queue_ for worker_.
  void work();
  void stop_worker();
  void rethrow_worker_failure();
  bool asynchronous_ = false;
  std::thread worker_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<mapping::MappingKeyframe> queue_;
  bool busy_ = false;      // the worker is inside the Mapper
  bool stopping_ = false;  // finish(): drain, then stop
  std::exception_ptr failure_;
  int64_t max_queue_ = 0;
  int64_t arrived_while_busy_ = 0;
  frontend::StageTimer enqueue_;  // the caller's time per add(), asynchronous mode
  bool preintegration_supported_ = true;
  std::optional<int64_t>
      fusion_initialized_by_ns_;                // first keyframe stamp with state().initialized
  std::optional<frontend::Keyframe> previous_;  // without points
  frontend::StageTimer time_;                   // per keyframe, and the final optimization
};

}  // namespace avm::pipeline

#endif  // AVM_FRAMEWORK_PIPELINE_MAPPING_STAGE_H_
