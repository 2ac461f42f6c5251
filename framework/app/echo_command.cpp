// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/app/echo_command.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "framework/app/exit_codes.h"
#include "framework/runtime/sensor_event.h"

namespace avm::app {
namespace {

std::atomic<bool> g_interrupted{false};

void on_signal(int) { g_interrupted = true; }

double yaw_deg(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0)) * 180.0 / M_PI;
}

std::string pose_text(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  char s[160];
  std::snprintf(s, sizeof(s), "x %.3f y %.3f z %.3f yaw %.2f deg", p.x(), p.y(), p.z(),
                yaw_deg(q));
  return s;
}

}  // namespace

std::string echo_line(const dds::Received& r) {
  const std::string stamp = runtime::format_stamp(r.stamp_ns);
  char s[400];
  switch (r.topic) {
    case dds::Topic::kPose:
      return "pose   " + stamp + " " + r.frame_id + ": " + pose_text(r.position, r.orientation);
    case dds::Topic::kOdometry:
      std::snprintf(s, sizeof(s), " | v %.3f %.3f m/s, w %.4f rad/s | sd x %.3g m, yaw %.3g rad",
                    r.twist[0], r.twist[1], r.twist[5], std::sqrt(r.pose_covariance[0]),
                    std::sqrt(r.pose_covariance[35]));
      return "odom   " + stamp + " " + r.frame_id + " -> " + r.child_frame_id + ": " +
             pose_text(r.position, r.orientation) + s;
    case dds::Topic::kTf: {
      std::string line = "tf     " + stamp;
      for (size_t i = 0; i < r.transforms.size(); ++i) {
        const dds::ReceivedTransform& t = r.transforms[i];
        line += (i ? "; " : " ") + t.frame_id + " -> " + t.child_frame_id + ": " +
                pose_text(t.translation, t.rotation);
      }
      return line;
    }
    case dds::Topic::kStatus: {
      const dds::StatusSample& st = r.status;
      std::snprintf(s, sizeof(s),
                    "%s, fusion %s, %s; frames %u, keyframes %u, submaps %u, loops %u, "
                    "optimizations %u (last %.1f ms); published %llu, dropped %llu, refused %llu",
                    st.initialized ? "initialized" : ("waiting for " + st.waiting_for).c_str(),
                    st.fusion_mode.c_str(), st.tracking_state.c_str(), st.frames, st.keyframes,
                    st.submaps, st.loops, st.optimizations, st.last_optimization_s * 1e3,
                    static_cast<unsigned long long>(st.published_samples),
                    static_cast<unsigned long long>(st.dropped_samples),
                    static_cast<unsigned long long>(st.refused_samples));
      return "status " + stamp + " " + s;
    }
    case dds::Topic::kMap: {
      std::string fields;
      for (const std::string& f : r.field_names) fields += (fields.empty() ? "" : ",") + f;
      std::snprintf(s, sizeof(s), "%u points (%s), %u bytes a point, %zu bytes", r.width,
                    fields.c_str(), r.point_step, r.data.size());
      return "map    " + stamp + " " + r.frame_id + ": " + s;
    }
  }
  return "";
}

void add_echo_command(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<EchoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "echo",
      "Subscribe to avm-slam's DDS topics and print every sample that arrives, with the "
      "receive rate of each topic.");
  cmd->footer(
      "Topics: pose (rt/<prefix>/pose, geometry_msgs/PoseStamped), odom (nav_msgs/Odometry), "
      "tf (rt/tf, tf2_msgs/TFMessage), status (avm_slam_msgs/Status, transient-local), map "
      "(sensor_msgs/PointCloud2, transient-local). docs/dds.md has the QoS.\n"
      "Stops on Ctrl-C, after --count samples or after --duration seconds.\n"
      "Exit codes: 0 done, 2 usage error, 1 DDS failure.");
  cmd->add_option("topic", options->topics, "pose, odom, tf, status, map (default: all)");
  cmd->add_option("--domain", options->domain_id,
                  "DDS domain id; -1 = $ROS_DOMAIN_ID when set, else 0")
      ->default_val(-1);
  cmd->add_option("--prefix", options->prefix, "topic prefix (output.dds.topic_prefix)")
      ->default_val("avm_slam");
  cmd->add_option("--peer", options->peers,
                  "unicast discovery peer (repeatable; default 127.0.0.1)");
  cmd->add_flag("--cyclone-config", options->cyclone_config,
                "discover by Cyclone's own configuration ($CYCLONEDDS_URI, else multicast) "
                "instead of unicast peers");
  cmd->add_option("--count", options->count, "stop after this many samples; 0 = no limit")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--duration", options->duration_s,
                  "stop after this many seconds; 0 = until interrupted")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--rate-period", options->rate_period_s,
                  "print receive rates every this many seconds")
      ->default_val(5.0)
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet", options->quiet, "print only the rates");
  cmd->callback([options, exit_code] { *exit_code = run_echo_command(*options); });
}

int run_echo_command(const EchoOptions& options) {
  dds::SubscriberOptions so;
  so.domain.domain_id = options.domain_id;
  so.domain.peers = options.cyclone_config ? std::vector<std::string>{} : options.peers;
  so.topic_prefix = options.prefix;
  try {
    if (!options.topics.empty()) {
      so.topics.clear();
      for (const std::string& t : options.topics) so.topics.push_back(dds::parse_topic(t));
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "avm-slam echo: " << e.what() << "\n";
    return kUsage;
  }
  try {
    dds::normalize_prefix(options.prefix);
  } catch (const std::invalid_argument& e) {
    std::cerr << "avm-slam echo: --prefix " << e.what() << "\n";
    return kUsage;
  }
  std::optional<dds::Subscriber> subscriber;
  try {
    subscriber.emplace(so);
  } catch (const std::invalid_argument& e) {
    std::cerr << "avm-slam echo: " << e.what() << "\n";
    return kUsage;
  } catch (const std::exception& e) {
    std::cerr << "avm-slam echo: " << e.what() << "\n";
    return kRuntimeFailure;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  Clock::time_point period_start = start;
  std::map<dds::Topic, int64_t> in_period;
  std::map<dds::Topic, int64_t> total;
  int64_t received = 0;
  const auto print_rates = [&](const char* what, double seconds,
                               const std::map<dds::Topic, int64_t>& counts) {
    std::string line = std::string("# ") + what;
    char s[64];
    std::snprintf(s, sizeof(s), " over %.1f s:", seconds);
    line += s;
    for (const dds::Topic t : so.topics) {
      const auto it = counts.find(t);
      const int64_t n = it == counts.end() ? 0 : it->second;
      std::snprintf(s, sizeof(s), " %s %lld (%.1f Hz)", dds::topic_short_name(t),
                    static_cast<long long>(n), seconds > 0 ? static_cast<double>(n) / seconds : 0.0);
      line += s;
    }
    std::cout << line << std::endl;
  };
  bool done = false;
  while (!done && !g_interrupted) {
    for (const dds::Received& r : subscriber->take(0.1)) {
      ++in_period[r.topic];
      ++total[r.topic];
      ++received;
      if (!options.quiet) std::cout << echo_line(r) << "\n";
      if (options.count > 0 && received >= options.count) {
        done = true;
        break;
      }
    }
    std::cout.flush();
    const Clock::time_point now = Clock::now();
    const double period = std::chrono::duration<double>(now - period_start).count();
    if (period >= options.rate_period_s) {
      print_rates("rates", period, in_period);
      in_period.clear();
      period_start = now;
    }
    if (options.duration_s > 0.0 &&
        std::chrono::duration<double>(now - start).count() >= options.duration_s) {
      done = true;
    }
  }
  print_rates("total", std::chrono::duration<double>(Clock::now() - start).count(), total);
  return kSuccess;
}

}  // namespace avm::app
