// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// DataClock: the clock of host services (abi.h avm_host_services::now_ns) in an offline run.
// It reads the stamp of the event being dispatched, which the executor sets before each
// consume(), so plugins see data time and never wall time (DESIGN.md §5 "Determinism").
// Before the first dispatch it reads 0.
//
// Lifetime: function() captures this object; it must outlive every plugin instance given the
// function. Thread-safety: now_ns() may be called from any thread (a plugin's own threads).
#ifndef AVM_FRAMEWORK_RUNTIME_DATA_CLOCK_H_
#define AVM_FRAMEWORK_RUNTIME_DATA_CLOCK_H_

#include <atomic>
#include <cstdint>
#include <functional>

namespace avm::runtime {

class DataClock {
 public:
  DataClock() = default;
  DataClock(const DataClock&) = delete;
  DataClock& operator=(const DataClock&) = delete;

  // The current data time [ns].
  int64_t now_ns() const { return now_ns_.load(std::memory_order_relaxed); }
  void set_now_ns(int64_t stamp_ns) { now_ns_.store(stamp_ns, std::memory_order_relaxed); }

  // For plugin::InstanceOptions::clock (the same type as plugin::Clock).
  std::function<int64_t()> function() const {
    return [this] { return now_ns(); };
  }

 private:
  std::atomic<int64_t> now_ns_{0};
};

}  // namespace avm::runtime

#endif  // AVM_FRAMEWORK_RUNTIME_DATA_CLOCK_H_
