// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/pipeline/mapping_stage.h"

#include <spdlog/spdlog.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "avm/sdk/sdk.h"
#include "framework/io/map_file.h"
#include "framework/io/map_image.h"
#include "framework/rig/sdk_rig.h"
#include "framework/runtime/sensor_event.h"

namespace avm::pipeline {
namespace {

using mapping::Pose2d;

// The prediction's covariance when neither a match nor a pre-integration gives one: 0.1 m and
// 1° per keyframe gap, about a wheel odometry's over a few metres.
const Eigen::Matrix3d kFallbackCovariance =
    Eigen::Vector3d(0.01, 0.01, std::pow(M_PI / 180.0, 2)).asDiagonal();

// The match's covariance multiplied by the tracker's gate factor (tracker.h), each eigenvalue
// capped at the unmeasured variance, so that inflating it keeps the edge's information
// well-conditioned.
Eigen::Matrix3d gated_covariance(const Eigen::Matrix3d& covariance, double inflation) {
  if (inflation == 1.0) return covariance;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(0.5 *
                                                             (covariance + covariance.transpose()));
  const Eigen::Vector3d values =
      (inflation * eigen.eigenvalues()).cwiseMin(frontend::kUnmeasuredMatchVariance).cwiseMax(0.0);
  return eigen.eigenvectors() * values.asDiagonal() * eigen.eigenvectors().transpose();
}

mapping::MapperOptions mapper_options(const config::BackendOptions& o) {
  if (o.pose_graph.mode == config::PoseGraphMode::kSe3) {
    throw sdk::invalid_argument(
        "backend.pose_graph.mode: se3 is not supported by the mapping back-end (it builds se2 "
        "graphs, DESIGN.md §5); set se2, or backend.enabled: false");
  }
  mapping::MapperOptions m;
  m.loop_query_keyframes = o.loop_query_keyframes;
  m.submap.keyframes_per_submap = o.submap.keyframes_per_submap;
  m.submap.next_submap_at = o.submap.next_submap_at;
  m.submap.voxel_m = o.submap.voxel_m;
  m.submap.kinematic_constraints = o.kinematic_constraints;
  m.submap.max_iterations = o.pose_graph.max_iterations;
  m.global.kinematic_constraints = o.kinematic_constraints;
  m.global.max_iterations = o.pose_graph.max_iterations;
  m.global.loop_loss.scale = o.pose_graph.loop_loss_scale;
  switch (o.pose_graph.loop_loss) {
    case config::LoopLoss::kNone:
      m.global.loop_loss.type = backend::RobustLossType::kNone;
      break;
    case config::LoopLoss::kHuber:
      m.global.loop_loss.type = backend::RobustLossType::kHuber;
      break;
    case config::LoopLoss::kCauchy:
      m.global.loop_loss.type = backend::RobustLossType::kCauchy;
      break;
  }
  return m;
}

io::StampedPose stamped(int64_t stamp_ns, const Pose2d& T) {
  const Eigen::Isometry3d iso = mapping::isometry_of(T);
  io::StampedPose out;
  out.stamp_ns = stamp_ns;
  out.p_ref_body = iso.translation();
  out.q_ref_body = Eigen::Quaterniond(iso.rotation()).normalized();
  return out;
}

Eigen::Isometry3d isometry(const io::StampedPose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = p.q_ref_body.normalized().toRotationMatrix();
  T.translation() = p.p_ref_body;
  return T;
}

}  // namespace

MappingStage::MappingStage(const config::BackendOptions& options,
                           std::vector<config::SemanticClass> classes,
                           const sdk::FusionMode* fusion, sdk::LoopDetector* detector,
                           bool record_input, bool asynchronous)
    : mapper_([&] {
        try {
          return mapping::Mapper(mapper_options(options), detector);
        } catch (const std::invalid_argument& e) {
          throw sdk::invalid_argument(e.what());
        }
      }()),
      classes_(std::move(classes)),
      fusion_(fusion),
      kinematic_enabled_(options.kinematic_constraints),
      loop_detection_(detector != nullptr) {
  if (record_input) input_log_.emplace();
  asynchronous_ = asynchronous;
  if (asynchronous_) worker_ = std::thread([this] { work(); });
}

MappingStage::~MappingStage() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    queue_.clear();  // destroyed without finish() (a failed run): abandon what waits
  }
  stop_worker();
}

void MappingStage::stop_worker() {
  if (!worker_.joinable()) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

void MappingStage::rethrow_worker_failure() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (failure_) std::rethrow_exception(failure_);
}

void MappingStage::work() {
  for (;;) {
    mapping::MappingKeyframe keyframe;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      busy_ = false;
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, and drained
      keyframe = std::move(queue_.front());
      queue_.pop_front();
      busy_ = true;
      if (failure_) continue;  // drain without work after a failure
    }
    try {
      const auto start = frontend::StageTimer::Clock::now();
      mapper_.add_keyframe(keyframe);
      time_.add_since(start);
      if (observer_) observer_(mapper_, keyframe.stamp_ns);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex_);
      failure_ = std::current_exception();
    }
  }
}

std::optional<mapping::RelativeConstraint> MappingStage::kinematic(int64_t from_ns, int64_t to_ns,
                                                                   Eigen::Matrix3d* covariance) {
  if (!preintegration_supported_ || fusion_ == nullptr || !fusion_initialized_by_ns_ ||
      from_ns < *fusion_initialized_by_ns_) {
    return std::nullopt;
  }
  try {
    const avm_preintegration p = fusion_->preintegrate(from_ns, to_ns);
    *covariance = rig::planar_covariance(p.covariance);
    return mapping::kinematic_constraint(p);
  } catch (const sdk::Error& e) {
    if (e.status() != AVM_ERROR_UNSUPPORTED) {
      throw;
    }
    preintegration_supported_ = false;
    spdlog::warn("mapping: the fusion mode does not pre-integrate ({}); no kinematic constraints",
                 e.what());
    return std::nullopt;
  }
}

void MappingStage::on_keyframe(const frontend::TrackedFrame& frame,
                               const frontend::Keyframe& keyframe) {
  mapping::MappingKeyframe kf;
  kf.id = keyframe.id;
  kf.stamp_ns = keyframe.stamp_ns;
  kf.T_odom_keyframe = mapping::planar_pose(keyframe.T_odom_base);
  kf.points = keyframe.points;
  if (!fusion_initialized_by_ns_ && fusion_ != nullptr) {
    try {
      if (fusion_->state().initialized != 0) fusion_initialized_by_ns_ = keyframe.stamp_ns;
    } catch (const sdk::Error& e) {
      if (e.status() != AVM_ERROR_UNSUPPORTED) throw;
      fusion_initialized_by_ns_ = keyframe.stamp_ns;  // no state(): the kernel's gate decides
    }
  }
  if (previous_) {
    Eigen::Matrix3d predicted = kFallbackCovariance;
    kf.kinematic = kinematic(previous_->stamp_ns, keyframe.stamp_ns, &predicted);
    const Eigen::Matrix3d tracked =
        frame.matched ? gated_covariance(rig::planar_covariance(frame.match.covariance),
                                         frame.match_inflation)
                      : predicted;
    try {
      kf.tracking = mapping::tracking_constraint(mapping::planar_pose(previous_->T_odom_base),
                                                 kf.T_odom_keyframe, tracked);
    } catch (const std::invalid_argument& e) {
      throw sdk::Error(AVM_ERROR_RUNTIME, "mapping: keyframe " + std::to_string(kf.id) +
                                              ": the tracking covariance: " + e.what());
    }
  }
  frontend::Keyframe listed = keyframe;
  listed.points.clear();
  previous_ = std::move(listed);
  add(kf);
}

void MappingStage::add(const mapping::MappingKeyframe& keyframe) {
  const auto start = frontend::StageTimer::Clock::now();
  if (input_log_) input_log_->append(keyframe);
  if (!asynchronous_) {
    mapper_.add_keyframe(keyframe);
    time_.add_since(start);
    if (observer_) observer_(mapper_, keyframe.stamp_ns);
    return;
  }
  rethrow_worker_failure();
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (busy_ || !queue_.empty()) ++arrived_while_busy_;
    queue_.push_back(keyframe);
    max_queue_ = std::max(max_queue_, static_cast<int64_t>(queue_.size()));
  }
  wake_.notify_one();
  enqueue_.add_since(start);
}

nlohmann::json MappingStage::timing() const {
  nlohmann::json t = time_.json();
  if (asynchronous_) t["enqueue"] = enqueue_.json();
  return t;
}

void MappingStage::finish(const std::vector<io::StampedPose>& tracked,
                          const io::RunDirectory& run) {
  stop_worker();  // asynchronous: the queue drained, the worker joined
  rethrow_worker_failure();
  const auto start = frontend::StageTimer::Clock::now();
  mapper_.finish();
  time_.add_since(start);
  if (observer_ && mapper_.stats().keyframes > 0) {
    observer_(mapper_, tracked.empty() ? 0 : tracked.back().stamp_ns);
  }

  std::vector<io::StampedPose> in_map;
  in_map.reserve(tracked.size());
  for (const io::StampedPose& p : tracked) {
    in_map.push_back(
        stamped(p.stamp_ns, mapper_.corrected(p.stamp_ns, mapping::planar_pose(isometry(p)))));
  }
  run.write_trajectory("trajectory_map.tum", in_map,
                       {"T_map_base of base_link at each perception frame: the tracked pose "
                        "corrected through its keyframe by the final global optimization",
                        "stamp tx ty tz qx qy qz qw"});
  std::vector<io::MapClass> classes;
  for (const config::SemanticClass& c : classes_) {
    classes.push_back({c.id, c.name, c.spq_weight});
  }
  const io::GlobalMap map = mapper_.global().global_map(std::move(classes));
  io::save_map(map, run.path() / "map.avmmap");
  io::write_map_png(map, run.path() / "map.png");
  if (loop_detection_) {
    write_loop_report(run);
  }
  if (input_log_) {
    run.write_text(mapping::kKeyframeLogFile, input_log_->bytes());
  }
}

void MappingStage::write_loop_report(const io::RunDirectory& run) const {
  std::string csv =
      "# every loop candidate the detector tried (docs/run-output.md); -1 = not computed\n"
      "keyframe,stamp,submap,accepted,distance_m,keyframe_prescore,submap_prescore,"
      "coarse_score,score,x,y,yaw,reason\n";
  for (const mapping::Mapper::LoopRow& row : mapper_.loop_rows()) {
    const avm_loop_candidate& c = row.candidate;
    const Pose2d T = mapping::planar_pose(rig::from_avm_pose(c.T_submap_keyframe));
    std::string reason(c.reason, strnlen(c.reason, sizeof(c.reason)));
    for (char& ch : reason) {
      if (ch == ',' || ch == '\n' || ch == '"') ch = ';';  // one CSV field, unquoted
    }
    char line[512];
    std::snprintf(
        line, sizeof(line), "%lld,%s,%lld,%d,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f,%.4f,%.5f,%s\n",
        static_cast<long long>(c.keyframe_id), runtime::format_stamp(row.keyframe_stamp_ns).c_str(),
        static_cast<long long>(c.submap_id), c.accepted != 0 ? 1 : 0, c.distance_m,
        c.keyframe_prescore, c.submap_prescore, c.coarse_score, c.score, T.x, T.y, T.theta,
        reason.c_str());
    csv += line;
  }
  run.write_text("loops.csv", csv);
}

nlohmann::json MappingStage::summary() const {
  const mapping::MappingStats s = mapper_.stats();
  return {{"keyframes", s.keyframes},
          {"submaps", s.submaps},
          {"optimizations", s.optimizations},
          {"loops", s.loops},
          {"loop_candidates", s.loop_candidates},
          {"loop_detector", loop_detection_},
          {"final_chi2", s.final_chi2},
          {"kinematic_constraints", kinematic_enabled_ && preintegration_supported_},
          {"asynchronous", asynchronous_},
          {"max_queue", max_queue_},
          {"arrived_while_busy", arrived_while_busy_}};
}

}  // namespace avm::pipeline
