// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/real_time_executor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <thread>

#include "avm/sdk/params.h"

namespace avm::runtime {

WallClock WallClock::steady() {
  using Clock = std::chrono::steady_clock;
  WallClock clock;
  clock.now_ns = [] {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
        .count();
  };
  clock.sleep_until = [](int64_t wall_ns) {
    std::this_thread::sleep_until(Clock::time_point(std::chrono::nanoseconds(wall_ns)));
  };
  return clock;
}

std::vector<std::string> validate(const RealTimeOptions& options) {
  std::vector<std::string> problems = validate(options.reorder);
  if (!(options.rate > 0.0 && options.rate <= 1000.0)) {
    problems.push_back("rate: must be in (0, 1000], got " +
                       sdk::ParamValue::format_double(options.rate));
  }
  return problems;
}

namespace {

RealTimeOptions checked(const RealTimeOptions& options, const WallClock& clock) {
  std::vector<std::string> problems = validate(options);
  if (!clock.now_ns || !clock.sleep_until) {
    problems.emplace_back("wall clock: empty function");
  }
  if (problems.empty()) {
    return options;
  }
  std::string message = "invalid real-time options";
  for (const auto& p : problems) {
    message += "; " + p;
  }
  throw std::invalid_argument(message);
}

// Holds each event back until it is due, then passes it on.
class PacedConsumer final : public EventConsumer {
 public:
  PacedConsumer(const WallClock& clock, double rate, EventConsumer* next, RealTimeSummary* summary)
      : clock_(clock), rate_(rate), next_(next), summary_(summary) {}

  void consume(const SensorEvent& event) override {
    if (!start_) {
      start_ = Start{clock_.now_ns(), event.stamp_ns};
    }
    const int64_t due_ns = start_->wall_ns + wall_offset_ns(event.stamp_ns - start_->stamp_ns);
    for (int64_t now = clock_.now_ns(); now < due_ns; now = clock_.now_ns()) {
      clock_.sleep_until(due_ns);
      ++summary_->sleeps;
    }
    summary_->max_lateness_ns = std::max(summary_->max_lateness_ns, clock_.now_ns() - due_ns);
    next_->consume(event);
  }

 private:
  struct Start {
    int64_t wall_ns;
    int64_t stamp_ns;
  };
  // Data time since the first event → wall time since the start; exact at rate 1.
  int64_t wall_offset_ns(int64_t data_ns) const {
    if (rate_ == 1.0) {
      return data_ns;
    }
    return static_cast<int64_t>(std::llround(static_cast<double>(data_ns) / rate_));
  }

  const WallClock& clock_;
  double rate_;
  EventConsumer* next_;
  RealTimeSummary* summary_;
  std::optional<Start> start_;
};

}  // namespace

RealTimeExecutor::RealTimeExecutor(const RealTimeOptions& options, WallClock wall_clock,
                                   DataClock* data_clock)
    : options_(checked(options, wall_clock)),
      wall_clock_(std::move(wall_clock)),
      data_clock_(data_clock) {}

RealTimeSummary RealTimeExecutor::run(const EventSource& source, EventConsumer& consumer) const {
  RealTimeSummary summary;
  PacedConsumer paced(wall_clock_, options_.rate, &consumer, &summary);
  summary.run = OfflineExecutor(options_.reorder, data_clock_).run(source, paced);
  return summary;
}

}  // namespace avm::runtime
