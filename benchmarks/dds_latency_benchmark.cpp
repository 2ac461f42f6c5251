// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Publish-to-receive latency of avm-slam's pose across two processes on loopback
// (docs/dds.md), next to Cyclone's own ddsperf ping/pong in the same job.
//
// The sender publishes through the kernel's dds::Publisher, exactly as a run does (queue,
// publishing thread, pose + odometry + tf per frame), at the pose topic's rate; each frame's
// stamp is the sender's steady clock when publish_frame() is called. The receiver, a second
// process (this program re-executed with --receive), subscribes to the pose topic only and
// takes the difference to its own steady clock on arrival (one host: CLOCK_MONOTONIC is
// shared). p50, p90, p99 and max over all samples; then ddsperf ping/pong (round trips,
// so about twice a one-way latency) at the same rate and the pose's payload size.
//
//   build/release/benchmarks/avm_dds_latency_benchmark [--samples 10000] [--rate 10]
//       [--domain 230] [--ddsperf-seconds 60]
// 10,000 samples at the simulator's 10 Hz take 1000 s.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "framework/dds/domain.h"
#include "framework/dds/publisher.h"
#include "framework/dds/subscriber.h"

namespace {

using Clock = std::chrono::steady_clock;

int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

struct Options {
  int samples = 10000;
  double rate_hz = 10.0;
  int domain = 230;
  int ddsperf_seconds = 60;
};

// The receiver: prints the sorted latencies' percentiles once `samples` poses arrived.
int receive(const Options& o) {
  avm::dds::SubscriberOptions so;
  so.domain.domain_id = o.domain;
  so.topics = {avm::dds::Topic::kPose};
  avm::dds::Subscriber subscriber(so);
  std::vector<double> latency_us;
  latency_us.reserve(static_cast<size_t>(o.samples));
  const auto give_up = Clock::now() + std::chrono::duration<double>(60.0 + o.samples / o.rate_hz * 2);
  while (latency_us.size() < static_cast<size_t>(o.samples) && Clock::now() < give_up) {
    for (const avm::dds::Received& r : subscriber.take(0.5)) {
      latency_us.push_back(static_cast<double>(now_ns() - r.stamp_ns) * 1e-3);
    }
  }
  if (latency_us.empty()) {
    std::fprintf(stderr, "receiver: no samples\n");
    return 1;
  }
  std::sort(latency_us.begin(), latency_us.end());
  const auto pct = [&](double p) {
    return latency_us[std::min(latency_us.size() - 1,
                               static_cast<size_t>(p * static_cast<double>(latency_us.size())))];
  };
  std::printf("avm-slam pose, publish_frame() to take(): %zu samples: p50 %.1f us, p90 %.1f us, "
              "p99 %.1f us, max %.1f us\n",
              latency_us.size(), pct(0.50), pct(0.90), pct(0.99), latency_us.back());
  return latency_us.size() == static_cast<size_t>(o.samples) ? 0 : 1;
}

int send(const Options& o, const char* self) {
  const pid_t receiver = ::fork();
  if (receiver == 0) {
    const std::string samples = std::to_string(o.samples), rate = std::to_string(o.rate_hz),
                      domain = std::to_string(o.domain);
    ::execl(self, self, "--receive", "--samples", samples.c_str(), "--rate", rate.c_str(),
            "--domain", domain.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  avm::dds::PublisherOptions po;
  po.domain.domain_id = o.domain;
  avm::dds::Publisher publisher(po);
  if (publisher.wait_for_subscribers(1, 30.0) < 1) {
    std::fprintf(stderr, "sender: the receiver did not match within 30 s\n");
    ::kill(receiver, SIGKILL);
    return 1;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // all endpoints matched
  const auto period = std::chrono::duration<double>(1.0 / o.rate_hz);
  auto next = Clock::now();
  avm::dds::FrameSample f;
  f.pose_covariance = avm::dds::fill_unobserved(avm::dds::Matrix6d::Identity() * 0.01);
  f.twist_covariance = f.pose_covariance;
  for (int i = 0; i < o.samples; ++i) {
    std::this_thread::sleep_until(next);
    next += std::chrono::duration_cast<Clock::duration>(period);
    f.T_odom_base.translation() << 0.1 * i, 0.0, 0.0;
    f.stamp_ns = now_ns();
    publisher.publish_frame(f);
  }
  int status = 0;
  ::waitpid(receiver, &status, 0);
  publisher.close();
  const avm::dds::PublisherCounts c = publisher.counts();
  std::printf("sender: %llu frames, %llu samples written, %llu dropped; longest enqueue %.1f us\n",
              static_cast<unsigned long long>(c.frames),
              static_cast<unsigned long long>(c.published),
              static_cast<unsigned long long>(c.dropped), static_cast<double>(c.max_enqueue_ns) * 1e-3);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

// ddsperf ping/pong with avm-slam's unicast discovery, at the same rate and payload size.
// ddsperf reports once a second (count, mean, percentiles, max of that second's round trips):
// over the whole run this prints the weighted mean, the median of the per-second medians and
// the largest maximum.
void ddsperf(const Options& o) {
  const std::string uri = avm::dds::unicast_config_xml({"127.0.0.1"});
  ::setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  const std::string domain = std::to_string(o.domain + 1);
  const std::string pong = "ddsperf -i " + domain + " -D " + std::to_string(o.ddsperf_seconds + 10) +
                           " pong >/dev/null 2>&1 &";
  // PoseStamped with frame "map": 4 + 4 + 4 + 4 bytes of header, 56 of pose = 72 bytes.
  const std::string ping = "ddsperf -i " + domain + " -D " + std::to_string(o.ddsperf_seconds) +
                           " ping " + std::to_string(static_cast<int>(o.rate_hz)) + "Hz size 72";
  std::printf("ddsperf ping/pong (round trips) at %d Hz, 72-byte payload, %d s: %s\n",
              static_cast<int>(o.rate_hz), o.ddsperf_seconds, ping.c_str());
  std::fflush(stdout);
  if (std::system(pong.c_str()) != 0) {
    std::printf("ddsperf pong failed to start (is cyclonedds-tools installed?)\n");
    return;
  }
  FILE* out = ::popen((ping + " 2>&1").c_str(), "r");
  if (out == nullptr) return;
  std::vector<double> medians;
  double weighted_mean = 0.0, max_us = 0.0;
  long count = 0;
  char line[512];
  while (std::fgets(line, sizeof(line), out) != nullptr) {
    double mean = 0, min = 0, p50 = 0, p90 = 0, p99 = 0, max = 0;
    long cnt = 0;
    const char* stats = std::strstr(line, " mean ");
    if (stats != nullptr &&
        std::sscanf(stats, " mean %lfus min %lfus 50%% %lfus 90%% %lfus 99%% %lfus max %lfus cnt %ld",
                    &mean, &min, &p50, &p90, &p99, &max, &cnt) == 7) {
      medians.push_back(p50);
      weighted_mean += mean * static_cast<double>(cnt);
      count += cnt;
      max_us = std::max(max_us, max);
    }
  }
  ::pclose(out);
  if (count == 0) {
    std::printf("ddsperf: no round trips reported\n");
    return;
  }
  std::sort(medians.begin(), medians.end());
  std::printf("ddsperf: %ld round trips: mean %.1f us, median of the per-second medians %.1f us, "
              "max %.1f us\n",
              count, weighted_mean / static_cast<double>(count), medians[medians.size() / 2],
              max_us);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  bool receiver = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&] {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return std::string(argv[++i]);
    };
    if (a == "--receive") {
      receiver = true;
    } else if (a == "--samples") {
      o.samples = std::stoi(value());
    } else if (a == "--rate") {
      o.rate_hz = std::stod(value());
    } else if (a == "--domain") {
      o.domain = std::stoi(value());
    } else if (a == "--ddsperf-seconds") {
      o.ddsperf_seconds = std::stoi(value());
    } else {
      std::fprintf(stderr,
                   "usage: %s [--samples N] [--rate HZ] [--domain ID] [--ddsperf-seconds S]\n",
                   argv[0]);
      return 2;
    }
  }
  if (receiver) return receive(o);
  std::printf("configuration: %d samples at %.1f Hz, domain %d, unicast discovery on 127.0.0.1, "
              "sender and receiver in two processes\n",
              o.samples, o.rate_hz, o.domain);
  std::fflush(stdout);
  const int rc = send(o, argv[0]);
  if (o.ddsperf_seconds > 0) ddsperf(o);
  return rc;
}
