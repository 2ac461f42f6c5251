// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace avm::sim {

void parallel_for(int count, int grain, int threads, const std::function<void(int, int)>& body) {
  if (count <= 0) {
    return;
  }
  grain = std::max(1, grain);
  const int chunks = (count + grain - 1) / grain;
  const int workers = std::max(1, std::min(threads, chunks));
  if (workers == 1) {
    body(0, count);
    return;
  }
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&] {
    for (;;) {
      const int chunk = next.fetch_add(1);
      if (chunk >= chunks) {
        return;
      }
      try {
        body(chunk * grain, std::min(count, (chunk + 1) * grain));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) {
          error = std::current_exception();
        }
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (int i = 1; i < workers; ++i) {
    pool.emplace_back(work);
  }
  work();
  for (auto& t : pool) {
    t.join();
  }
  if (error) {
    std::rethrow_exception(error);
  }
}

}  // namespace avm::sim
