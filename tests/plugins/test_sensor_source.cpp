// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// test_sensor_source: a synthetic vehicle driving a known path, for the runtime tests.
//
// From t0_s for duration_s the vehicle drives at constant speed v and yaw rate ω (a circle, or a
// line for ω = 0), starting at the origin of `world` heading along x. It emits, interleaved by
// time (ties in the order imu, wheels, cameras, ground truth):
//   - IMU (imu frame = base_link) at imu_rate_hz: gyro (0, 0, ω) [rad/s]; specific force
//     (0, v·ω, g) [m/s²] (centripetal towards the turn's centre, plus gravity's reaction);
//   - wheels at wheel_rate_hz: cumulative signed ticks of FL, FR, RL, RR, floored, from the
//     distance each wheel rolls (rear wheels v ∓ ω·track/2; steered front wheels at the
//     wheelbase the magnitude of the velocity of their contact point);
//   - camera sets at camera_rate_hz: camera_count tiny GRAY8 images whose pattern encodes the
//     frame and camera index;
//   - ground truth T_world_base at each camera stamp, right after the camera set.
// provide_imu / provide_wheels switch a sensor off; imu_start_s / wheels_start_s delay its
// first sample (the vehicle moves from t0 regardless); camera_delay_s emits each camera set
// (and its ground truth) only after the motion samples up to its stamp + the delay, as a
// source with processing latency would; duplicate_stamp_every = N > 0 emits every N-th IMU
// and wheel sample twice with the same stamp. Stamps are integer nanoseconds: first +
// k·round(1e9 / rate), up to and including t0 + duration.
//
// API minor 2 extras (test_source_payloads.h), all off by default: `bev` emits a BGR8 BEV frame
// of bev_width × bev_height at each camera stamp, right after the camera set; `truth_images`
// the three truth images of that frame after its ground truth; `truth_rate_hz` > 0 adds
// ground-truth poses at that rate between the camera stamps (a stamp that is also a camera
// stamp is emitted once, with the camera set); `camera_stagger_us` stamps camera k's exposure
// k × this after the trigger (the event keeps the trigger stamp); `rig` returns a rig.yaml of
// the configured cameras and BEV; `truth_files` returns two static truth files. source_info()
// gives the counts and the span of the configured drive.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "avm/sdk/sdk.h"
#include "test_source_payloads.h"

namespace {

constexpr double kGravity = 9.80665;  // [m/s²]

int64_t to_ns(double seconds) { return std::llround(seconds * 1e9); }

// One periodic stream of stamps.
struct Schedule {
  bool enabled = false;
  int64_t next_ns = 0;
  int64_t period_ns = 1;
  int64_t end_ns = 0;
  int64_t emit_delay_ns = 0;  // emitted when the others reach next_ns + emit_delay_ns
  int64_t emitted = 0;        // samples emitted so far (duplicates not counted)

  bool active() const { return enabled && next_ns <= end_ns; }
  int64_t emit_key() const { return next_ns + emit_delay_ns; }
};

class TestSensorSource final : public avm::sdk::SourcePlugin {
 public:
  explicit TestSensorSource(const avm::sdk::PluginContext& context)
      : SourcePlugin(context),
        t0_ns_(to_ns(params().get_double("t0_s"))),
        speed_(params().get_double("speed_mps")),
        yaw_rate_(params().get_double("yaw_rate_rps")),
        radius_(params().get_double("wheel_radius_m")),
        track_(params().get_double("track_m")),
        wheelbase_(params().get_double("wheelbase_m")),
        ticks_per_rev_(static_cast<double>(params().get_int("ticks_per_rev"))),
        duplicate_every_(params().get_int("duplicate_stamp_every")),
        images_(static_cast<size_t>(params().get_int("camera_count")),
                avm::sdk::Image(static_cast<int32_t>(params().get_int("image_width")),
                                static_cast<int32_t>(params().get_int("image_height")),
                                AVM_PIXEL_GRAY8)),
        views_(images_.size()),
        stagger_ns_(std::llround(params().get_double("camera_stagger_us") * 1e3)),
        provide_bev_(params().get_bool("bev")),
        provide_truth_images_(params().get_bool("truth_images")) {
    const int64_t end_ns = t0_ns_ + to_ns(params().get_double("duration_s"));
    const auto schedule = [&](bool enabled, const char* start, const char* rate) {
      Schedule s;
      s.enabled = enabled;
      s.next_ns = t0_ns_ + (start != nullptr ? to_ns(params().get_double(start)) : 0);
      s.period_ns = std::max<int64_t>(1, std::llround(1e9 / params().get_double(rate)));
      s.end_ns = end_ns;
      return s;
    };
    streams_[kImu] = schedule(params().get_bool("provide_imu"), "imu_start_s", "imu_rate_hz");
    streams_[kWheels] =
        schedule(params().get_bool("provide_wheels"), "wheels_start_s", "wheel_rate_hz");
    streams_[kCameras] = schedule(true, nullptr, "camera_rate_hz");
    streams_[kCameras].emit_delay_ns = to_ns(params().get_double("camera_delay_s"));
    const double truth_rate = params().get_double("truth_rate_hz");
    streams_[kTruth] = schedule(truth_rate > 0.0, nullptr, "camera_rate_hz");
    if (truth_rate > 0.0) {
      streams_[kTruth].period_ns = std::max<int64_t>(1, std::llround(1e9 / truth_rate));
    }
    const auto bev_width = static_cast<int32_t>(params().get_int("bev_width"));
    const auto bev_height = static_cast<int32_t>(params().get_int("bev_height"));
    if (provide_bev_ || provide_truth_images_) {
      bev_.reset(bev_width, bev_height, AVM_PIXEL_BGR8);
      labels_.reset(bev_width, bev_height, AVM_PIXEL_LABEL8);
      flare_free_.reset(bev_width, bev_height, AVM_PIXEL_BGR8);
      flare_mask_.reset(bev_width, bev_height, AVM_PIXEL_GRAY8);
    }
    if (params().get_bool("rig")) {
      rig_ = avm::test_source::rig_yaml(params().get_int("camera_count"),
                                        params().get_int("image_width"),
                                        params().get_int("image_height"), bev_width, bev_height);
    }
    if (params().get_bool("truth_files")) {
      truth_files_ = avm::test_source::truth_files();
    }
  }

  static avm::sdk::PluginInfo info() {
    using avm::sdk::ParamSpec;
    return {
        "test_sensor_source",
        "1.0.0",
        "synthetic vehicle on a constant-speed, constant-yaw-rate path (runtime tests)",
        {ParamSpec::Double("t0_s", 1.0, "s", "stamp of the start").range(0.0, 1e6),
         ParamSpec::Double("duration_s", 10.0, "s", "length of the drive").range(1e-3, 86400.0),
         ParamSpec::Double("speed_mps", 2.0, "m/s", "forward speed v").range(-30.0, 30.0),
         ParamSpec::Double("yaw_rate_rps", 0.2, "rad/s", "yaw rate ω").range(-3.0, 3.0),
         ParamSpec::Double("imu_rate_hz", 200.0, "Hz", "IMU rate").range(1.0, 2000.0),
         ParamSpec::Double("wheel_rate_hz", 50.0, "Hz", "wheel encoder rate").range(1.0, 1000.0),
         ParamSpec::Double("camera_rate_hz", 10.0, "Hz", "camera set rate").range(0.1, 100.0),
         ParamSpec::Int("camera_count", 4, "", "images per camera set").range(1, 8),
         ParamSpec::Int("image_width", 8, "px", "width of each image").range(1, 64),
         ParamSpec::Int("image_height", 8, "px", "height of each image").range(1, 64),
         ParamSpec::Double("wheel_radius_m", 0.3, "m", "wheel radius").range(0.05, 2.0),
         ParamSpec::Double("track_m", 1.6, "m", "track, front and rear").range(0.2, 5.0),
         ParamSpec::Double("wheelbase_m", 2.7, "m", "rear to front axle").range(0.2, 10.0),
         ParamSpec::Int("ticks_per_rev", 4096, "", "encoder ticks per revolution")
             .range(1, 10'000'000),
         ParamSpec::Bool("provide_imu", true, "emit IMU samples"),
         ParamSpec::Bool("provide_wheels", true, "emit wheel samples"),
         ParamSpec::Double("imu_start_s", 0.0, "s", "delay of the first IMU sample after t0")
             .range(0.0, 86400.0),
         ParamSpec::Double("wheels_start_s", 0.0, "s", "delay of the first wheel sample")
             .range(0.0, 86400.0),
         ParamSpec::Double("camera_delay_s", 0.0, "s", "emit each camera set this much late")
             .range(0.0, 10.0),
         ParamSpec::Int("duplicate_stamp_every", 0, "",
                        "emit every N-th IMU and wheel sample twice (0 = never)")
             .range(0, 1'000'000),
         ParamSpec::Bool("bev", false, "emit a BGR8 BEV frame at each camera stamp"),
         ParamSpec::Int("bev_width", 24, "px", "BEV width").range(16, 256),
         ParamSpec::Int("bev_height", 20, "px", "BEV height").range(16, 256),
         ParamSpec::Bool("truth_images", false, "emit truth images at each camera stamp"),
         ParamSpec::Double("truth_rate_hz", 0.0, "Hz",
                           "extra ground-truth poses at this rate (0 = camera stamps only)")
             .range(0.0, 2000.0),
         ParamSpec::Double("camera_stagger_us", 0.0, "us",
                           "camera k's exposure stamp is k times this after the trigger")
             .range(0.0, 10000.0),
         ParamSpec::Bool("rig", false, "give a rig.yaml of the configured cameras"),
         ParamSpec::Bool("truth_files", false, "give two static truth files")}};
  }

  uint32_t provided_sensors() const override {
    uint32_t mask = AVM_SENSOR_CAMERAS | AVM_SENSOR_GROUND_TRUTH;
    if (provide_bev_) {
      mask |= AVM_SENSOR_BEV;
    }
    if (provide_truth_images_) {
      mask |= AVM_SENSOR_TRUTH_IMAGES;
    }
    if (streams_[kImu].enabled) {
      mask |= AVM_SENSOR_IMU;
    }
    if (streams_[kWheels].enabled) {
      mask |= AVM_SENSOR_WHEELS;
    }
    return mask;
  }

  const std::string& rig_yaml() const override { return rig_; }
  const std::vector<TruthFile>& truth_files() const override { return truth_files_; }

  avm_source_info source_info() const override {
    avm_source_info info{};
    const Schedule& cameras = streams_[kCameras];
    info.start_ns = cameras.next_ns;
    info.end_ns = cameras.next_ns;
    const auto count = [&info](const Schedule& s) -> int64_t {
      if (!s.enabled || s.next_ns > s.end_ns) {
        return 0;
      }
      const int64_t n = (s.end_ns - s.next_ns) / s.period_ns + 1;
      info.start_ns = std::min(info.start_ns, s.next_ns);
      info.end_ns = std::max(info.end_ns, s.next_ns + (n - 1) * s.period_ns);
      return n;
    };
    const auto with_duplicates = [this](int64_t n) {
      return n + (duplicate_every_ > 0 ? n / duplicate_every_ : 0);
    };
    info.camera_frames = count(cameras);
    info.bev_frames = provide_bev_ ? info.camera_frames : 0;
    info.imu_samples = with_duplicates(count(streams_[kImu]));
    info.wheel_samples = with_duplicates(count(streams_[kWheels]));
    info.truth_poses = info.camera_frames;
    const Schedule& truth = streams_[kTruth];
    for (int64_t n = count(truth), j = 0; j < n; ++j) {
      info.truth_poses += on_camera_stamp(truth.next_ns + j * truth.period_ns) ? 0 : 1;
    }
    return info;
  }

  bool next(avm_source_event* event) override {
    *event = avm_source_event{};
    if (pending_ < pending_count_) {
      fill_pending(pending_order_[pending_++], event);
      return true;
    }
    if (pending_duplicate_ >= 0) {
      fill_motion(pending_duplicate_, event);
      pending_duplicate_ = -1;
      return true;
    }
    int chosen = -1;
    for (int s = 0; s < kStreamCount; ++s) {  // ties: the first stream in the fixed order
      if (streams_[s].active() &&
          (chosen < 0 || streams_[s].emit_key() < streams_[chosen].emit_key())) {
        chosen = s;
      }
    }
    if (chosen < 0) {
      return false;
    }
    Schedule& stream = streams_[chosen];
    const int64_t stamp_ns = stream.next_ns;
    stream.next_ns += stream.period_ns;
    ++stream.emitted;
    if (chosen == kCameras) {
      fill_cameras(stamp_ns, stream.emitted - 1, event);
      return true;
    }
    if (chosen == kTruth) {
      if (on_camera_stamp(stamp_ns)) {
        return next(event);  // the camera set brings this pose
      }
      truth_ = truth_at(stamp_ns);
      fill_pending(kTruth, event);
      return true;
    }
    if (chosen == kImu) {
      imu_ = imu_sample(stamp_ns);
    } else {
      wheels_ = wheel_sample(stamp_ns);
    }
    if (duplicate_every_ > 0 && stream.emitted % duplicate_every_ == 0) {
      pending_duplicate_ = chosen;
    }
    fill_motion(chosen, event);
    return true;
  }

 private:
  // kTruth: the extra ground-truth stream; kBevFrame and kTruthImages only ever pend.
  enum Stream {
    kImu = 0,
    kWheels = 1,
    kCameras = 2,
    kTruth = 3,
    kStreamCount = 4,
    kBevFrame = 5,
    kTruthImages = 6
  };

  bool on_camera_stamp(int64_t stamp_ns) const {
    const Schedule& c = streams_[kCameras];
    const int64_t first = c.next_ns - c.emitted * c.period_ns;
    return stamp_ns >= first && stamp_ns <= c.end_ns && (stamp_ns - first) % c.period_ns == 0;
  }

  void fill_pending(int what, avm_source_event* event) const {
    event->stamp_ns = truth_.stamp_ns;
    if (what == kTruth) {
      event->kind = AVM_SENSOR_GROUND_TRUTH;
      event->ground_truth = &truth_;
    } else if (what == kBevFrame) {
      event->kind = AVM_SENSOR_BEV;
      event->images = &bev_view_;
      event->image_count = 1;
    } else {
      event->kind = AVM_SENSOR_TRUTH_IMAGES;
      event->images = truth_views_.data();
      event->image_count = truth_views_.size();
    }
  }

  double elapsed_s(int64_t stamp_ns) const { return 1e-9 * static_cast<double>(stamp_ns - t0_ns_); }

  avm_imu_sample imu_sample(int64_t stamp_ns) const {
    avm_imu_sample s{};
    s.stamp_ns = stamp_ns;
    s.gyro[2] = yaw_rate_;
    s.accel[1] = speed_ * yaw_rate_;
    s.accel[2] = kGravity;
    return s;
  }

  avm_wheel_sample wheel_sample(int64_t stamp_ns) const {
    // Velocity of each contact point: v_base + ω × r, r = (x, y) in base_link.
    const double half = 0.5 * track_;
    const double rear_left = speed_ - yaw_rate_ * half;
    const double rear_right = speed_ + yaw_rate_ * half;
    const double lateral = yaw_rate_ * wheelbase_;
    const auto steered = [lateral](double forward) {
      return std::copysign(std::hypot(forward, lateral), forward);
    };
    const std::array<double, 4> speeds = {steered(rear_left), steered(rear_right), rear_left,
                                          rear_right};
    const double ticks_per_m = ticks_per_rev_ / (2.0 * M_PI * radius_);
    avm_wheel_sample s{};
    s.stamp_ns = stamp_ns;
    for (size_t i = 0; i < speeds.size(); ++i) {
      s.ticks[i] = static_cast<int64_t>(std::floor(speeds[i] * elapsed_s(stamp_ns) * ticks_per_m));
    }
    s.valid_mask = 0xF;
    return s;
  }

  avm_stamped_pose truth_at(int64_t stamp_ns) const {
    const double t = elapsed_s(stamp_ns);
    const double yaw = yaw_rate_ * t;
    avm_stamped_pose p{};
    p.stamp_ns = stamp_ns;
    if (std::fabs(yaw_rate_) > 1e-12) {
      p.pose.translation[0] = speed_ / yaw_rate_ * std::sin(yaw);
      p.pose.translation[1] = speed_ / yaw_rate_ * (1.0 - std::cos(yaw));
    } else {
      p.pose.translation[0] = speed_ * t;
    }
    p.pose.rotation_xyzw[2] = std::sin(0.5 * yaw);
    p.pose.rotation_xyzw[3] = std::cos(0.5 * yaw);
    return p;
  }

  void fill_motion(int stream, avm_source_event* event) const {
    if (stream == kImu) {
      event->kind = AVM_SENSOR_IMU;
      event->stamp_ns = imu_.stamp_ns;
      event->imu = &imu_;
    } else {
      event->kind = AVM_SENSOR_WHEELS;
      event->stamp_ns = wheels_.stamp_ns;
      event->wheels = &wheels_;
    }
  }

  void fill_cameras(int64_t stamp_ns, int64_t frame, avm_source_event* event) {
    for (size_t k = 0; k < images_.size(); ++k) {
      avm::sdk::Image& image = images_[k];
      image.set_stamp_ns(stamp_ns + static_cast<int64_t>(k) * stagger_ns_);
      for (int32_t r = 0; r < image.height(); ++r) {
        for (int32_t c = 0; c < image.width(); ++c) {
          image.row(r)[c] = static_cast<uint8_t>(
              (frame * 17 + static_cast<int64_t>(k) * 64 + int64_t{r} * 8 + int64_t{c} * 3) & 0xFF);
        }
      }
      views_[k] = image.view();
    }
    truth_ = truth_at(stamp_ns);
    pending_ = 0;
    pending_count_ = 0;
    if (provide_bev_ || provide_truth_images_) {
      avm::test_source::fill_bev(frame, &bev_);
      bev_.set_stamp_ns(stamp_ns);
      bev_view_ = bev_.view();
    }
    if (provide_bev_) {
      pending_order_[pending_count_++] = kBevFrame;
    }
    pending_order_[pending_count_++] = kTruth;
    if (provide_truth_images_) {
      avm::test_source::fill_truth(frame, bev_, &labels_, &flare_free_, &flare_mask_);
      stamp_truth_images(stamp_ns);
      pending_order_[pending_count_++] = kTruthImages;
    }
    event->kind = AVM_SENSOR_CAMERAS;
    event->stamp_ns = stamp_ns;
    event->images = views_.data();
    event->image_count = views_.size();
  }

  void stamp_truth_images(int64_t stamp_ns) {
    labels_.set_stamp_ns(stamp_ns);
    flare_free_.set_stamp_ns(stamp_ns);
    flare_mask_.set_stamp_ns(stamp_ns);
    truth_views_ = {labels_.view(), flare_free_.view(), flare_mask_.view()};
  }

  int64_t t0_ns_;
  double speed_, yaw_rate_, radius_, track_, wheelbase_, ticks_per_rev_;
  int64_t duplicate_every_;
  std::array<Schedule, kStreamCount> streams_{};
  // The views handed out stay valid until the next call (abi.h "Ownership").
  std::vector<avm::sdk::Image> images_;
  std::vector<avm_image_view> views_;
  avm_imu_sample imu_{};
  avm_wheel_sample wheels_{};
  avm_stamped_pose truth_{};
  int pending_duplicate_ = -1;
  // What follows a camera set at its stamp, in dispatch order: bev, ground truth, truth images.
  std::array<int, 3> pending_order_{};
  int pending_count_ = 0;
  int pending_ = 0;
  int64_t stagger_ns_;
  bool provide_bev_, provide_truth_images_;
  avm::sdk::Image bev_, labels_, flare_free_, flare_mask_;
  avm_image_view bev_view_{};
  std::array<avm_image_view, 3> truth_views_{};
  std::string rig_;
  std::vector<TruthFile> truth_files_;
};

}  // namespace

AVM_REGISTER_PLUGIN(TestSensorSource)
