// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/dds/publisher.h"

#include <spdlog/spdlog.h>

#include <cstring>
#include <stdexcept>

#include "avm_slam_msgs.h"
#include "geometry_msgs.h"
#include "nav_msgs.h"
#include "sensor_msgs.h"
#include "tf2_msgs.h"

namespace avm::dds {
namespace {

using Clock = std::chrono::steady_clock;

// Strings on the wire point at these; the writer copies them during dds_write().
char kMapFrame[] = "map";
char kOdomFrame[] = "odom";
char kBaseFrame[] = "base_link";

void set_header(std_msgs_msg_dds__Header_* h, int64_t stamp, char* frame) {
  const RosTime t = ros_time(stamp);
  h->stamp.sec = t.sec;
  h->stamp.nanosec = t.nanosec;
  h->frame_id = frame;
}

template <typename Point>
void set_xyz(Point* p, const Eigen::Vector3d& v) {
  p->x = v.x();
  p->y = v.y();
  p->z = v.z();
}

void set_quaternion(geometry_msgs_msg_dds__Quaternion_* q, const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond e(R);
  q->x = e.x();
  q->y = e.y();
  q->z = e.z();
  q->w = e.w();
}

void set_transform(geometry_msgs_msg_dds__TransformStamped_* t, int64_t stamp, char* parent,
                   char* child, const Eigen::Isometry3d& T) {
  set_header(&t->header, stamp, parent);
  t->child_frame_id = child;
  set_xyz(&t->transform.translation, T.translation());
  set_quaternion(&t->transform.rotation, T.linear());
}

dds_entity_t create_writer(dds_entity_t participant, Topic topic, const std::string& name,
                           const TopicQos& q) {
  const QosPtr qos = make_qos(q);
  const dds_entity_t t = create_topic(participant, topic_descriptor(topic), name, qos.get());
  const dds_entity_t w = dds_create_writer(participant, t, qos.get(), nullptr);
  if (w < 0) {
    throw std::runtime_error("DDS: cannot create the writer of '" + name +
                             "': " + retcode_text(w));
  }
  return w;
}

}  // namespace

Publisher::Publisher(const PublisherOptions& options)
    : options_(options),
      prefix_(normalize_prefix(options.topic_prefix)),
      participant_(options.domain) {
  if (options_.queue_capacity < 1) {
    throw std::invalid_argument("output.dds.queue_capacity must be ≥ 1");
  }
  for (const Topic topic : kTopics) {
    TopicQos q;
    q.transient_local = topic_transient_local(topic);
    q.depth = q.transient_local ? 1 : options_.history_depth;
    q.deadline_s = (topic == Topic::kPose || topic == Topic::kOdometry) ? options_.deadline_s : 0.0;
    writers_[static_cast<int>(topic)] =
        create_writer(participant_.handle(), topic, topic_name(prefix_, topic), q);
  }
  thread_ = std::thread([this] { run(); });
}

Publisher::~Publisher() { close(); }

int Publisher::wait_for_subscribers(int count, double timeout_s) {
  const dds_entity_t w = writers_[static_cast<int>(Topic::kPose)];
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  dds_publication_matched_status_t st{};
  while (true) {
    dds_get_publication_matched_status(w, &st);
    if (static_cast<int>(st.current_count) >= count || Clock::now() >= deadline) {
      return static_cast<int>(st.current_count);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void Publisher::note_enqueue(Clock::time_point start) {
  const int64_t ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start).count();
  if (ns > counts_.max_enqueue_ns) counts_.max_enqueue_ns = ns;
}

void Publisher::publish_frame(const FrameSample& frame) {
  const Clock::time_point start = Clock::now();
  const bool valid = valid_frame(frame);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!valid) {
      ++counts_.refused;
    } else {
      if (frames_.size() >= static_cast<size_t>(options_.queue_capacity)) {
        frames_.pop_front();
        ++counts_.dropped;
      }
      frames_.push_back(frame);
      ++counts_.frames;
    }
    note_enqueue(start);
  }
  if (valid) wake_.notify_one();
}

void Publisher::publish_status(const StatusSample& status) {
  const Clock::time_point start = Clock::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_status_ = status;
    note_enqueue(start);
  }
  wake_.notify_one();
}

void Publisher::publish_map(MapCloud map) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (pending_map_) ++counts_.dropped;
    pending_map_ = std::move(map);
  }
  wake_.notify_one();
}

void Publisher::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    closed_ = true;
    stopping_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

PublisherCounts Publisher::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

void Publisher::count_write(dds_return_t rc, const char* topic) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (rc == DDS_RETCODE_OK) {
    ++counts_.published;
    return;
  }
  ++counts_.dropped;
  if (rc != DDS_RETCODE_TIMEOUT) {
    spdlog::warn("DDS: writing {} failed: {}", topic, retcode_text(rc));
  }
}

void Publisher::run() {
  last_status_time_ = Clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    const auto period = std::chrono::duration<double>(options_.status_period_s);
    wake_.wait_until(lock, last_status_time_ + std::chrono::duration_cast<Clock::duration>(period),
                     [&] { return stopping_ || !frames_.empty() || pending_status_ || pending_map_; });
    // Frames first, in order, then the newest status and map.
    while (!frames_.empty()) {
      const FrameSample frame = std::move(frames_.front());
      frames_.pop_front();
      lock.unlock();
      write_frame(frame);
      lock.lock();
    }
    std::optional<StatusSample> status = std::move(pending_status_);
    pending_status_.reset();
    std::optional<MapCloud> map = std::move(pending_map_);
    pending_map_.reset();
    const bool stopping = stopping_;
    lock.unlock();
    if (map) write_map(*map);
    if (status) {
      write_status(std::move(*status));
    } else if (last_status_ && Clock::now() - last_status_time_ >= period) {
      write_status(*last_status_);  // the 1 Hz repeat, with fresh counters
    }
    lock.lock();
    if (stopping && frames_.empty() && !pending_status_ && !pending_map_) break;
  }
}

void Publisher::write_frame(const FrameSample& f) {
  const Eigen::Isometry3d T_map_base = f.T_map_odom * f.T_odom_base;

  geometry_msgs_msg_dds__PoseStamped_ pose{};
  set_header(&pose.header, f.stamp_ns, kMapFrame);
  set_xyz(&pose.pose.position, T_map_base.translation());
  set_quaternion(&pose.pose.orientation, T_map_base.linear());
  count_write(dds_write(writers_[static_cast<int>(Topic::kPose)], &pose), "pose");

  nav_msgs_msg_dds__Odometry_ odom{};
  set_header(&odom.header, f.stamp_ns, kOdomFrame);
  odom.child_frame_id = kBaseFrame;
  set_xyz(&odom.pose.pose.position, f.T_odom_base.translation());
  set_quaternion(&odom.pose.pose.orientation, f.T_odom_base.linear());
  for (size_t i = 0; i < 36; ++i) {
    odom.pose.covariance[i] = f.pose_covariance[i];
    odom.twist.covariance[i] = f.twist_covariance[i];
  }
  set_xyz(&odom.twist.twist.linear, Eigen::Vector3d(f.twist.head<3>()));
  set_xyz(&odom.twist.twist.angular, Eigen::Vector3d(f.twist.tail<3>()));
  count_write(dds_write(writers_[static_cast<int>(Topic::kOdometry)], &odom), "odom");

  geometry_msgs_msg_dds__TransformStamped_ transforms[2]{};
  set_transform(&transforms[0], f.stamp_ns, kMapFrame, kOdomFrame, f.T_map_odom);
  set_transform(&transforms[1], f.stamp_ns, kOdomFrame, kBaseFrame, f.T_odom_base);
  tf2_msgs_msg_dds__TFMessage_ tf{};
  tf.transforms._buffer = transforms;
  tf.transforms._length = options_.publish_odom_tf ? 2 : 1;
  tf.transforms._maximum = tf.transforms._length;
  tf.transforms._release = false;
  count_write(dds_write(writers_[static_cast<int>(Topic::kTf)], &tf), "tf");
}

void Publisher::write_status(StatusSample s) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s.published_samples = counts_.published;
    s.dropped_samples = counts_.dropped;
    s.refused_samples = counts_.refused;
  }
  // On change, and otherwise at the status period.
  const Clock::time_point now = Clock::now();
  if (last_status_ && same_state(*last_status_, s) &&
      now - last_status_time_ < std::chrono::duration<double>(options_.status_period_s)) {
    last_status_ = s;
    return;
  }
  avm_slam_msgs_msg_dds__Status_ m{};
  set_header(&m.header, s.stamp_ns, kMapFrame);
  m.initialized = s.initialized;
  m.waiting_for = const_cast<char*>(s.waiting_for.c_str());
  m.fusion_mode = const_cast<char*>(s.fusion_mode.c_str());
  m.tracking_state = const_cast<char*>(s.tracking_state.c_str());
  m.frames = s.frames;
  m.keyframes = s.keyframes;
  m.submaps = s.submaps;
  m.loops = s.loops;
  m.optimizations = s.optimizations;
  const RosTime t = ros_time(s.last_optimization_stamp_ns);
  m.last_optimization_stamp.sec = t.sec;
  m.last_optimization_stamp.nanosec = t.nanosec;
  m.last_optimization_s = s.last_optimization_s;
  m.published_samples = s.published_samples;
  m.dropped_samples = s.dropped_samples;
  m.refused_samples = s.refused_samples;
  count_write(dds_write(writers_[static_cast<int>(Topic::kStatus)], &m), "status");
  last_status_ = std::move(s);
  last_status_time_ = now;
}

void Publisher::write_map(const MapCloud& map) {
  std::vector<uint8_t> data(map.points.size() * kCloudPointStep, 0);
  for (size_t i = 0; i < map.points.size(); ++i) {
    const CloudPoint& p = map.points[i];
    uint8_t* out = data.data() + i * kCloudPointStep;
    std::memcpy(out + 0, &p.x, 4);
    std::memcpy(out + 4, &p.y, 4);
    std::memcpy(out + 8, &p.z, 4);
    out[12] = p.class_id;
  }
  char names[4][9] = {"x", "y", "z", "class_id"};
  sensor_msgs_msg_dds__PointField_ fields[4]{};
  const uint32_t offsets[4] = {0, 4, 8, 12};
  const uint8_t types[4] = {7, 7, 7, 2};  // FLOAT32, FLOAT32, FLOAT32, UINT8
  for (int i = 0; i < 4; ++i) {
    fields[i].name = names[i];
    fields[i].offset = offsets[i];
    fields[i].datatype = types[i];
    fields[i].count = 1;
  }
  sensor_msgs_msg_dds__PointCloud2_ m{};
  set_header(&m.header, map.stamp_ns, kMapFrame);
  m.height = 1;
  m.width = static_cast<uint32_t>(map.points.size());
  m.fields._buffer = fields;
  m.fields._length = m.fields._maximum = 4;
  m.fields._release = false;
  m.is_bigendian = false;
  m.point_step = kCloudPointStep;
  m.row_step = static_cast<uint32_t>(data.size());
  m.data._buffer = data.data();
  m.data._length = m.data._maximum = static_cast<uint32_t>(data.size());
  m.data._release = false;
  m.is_dense = true;
  count_write(dds_write(writers_[static_cast<int>(Topic::kMap)], &m), "map");
}

}  // namespace avm::dds
