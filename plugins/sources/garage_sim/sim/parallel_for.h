// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// parallel_for: runs body(begin, end) over [0, count) in chunks of `grain` items on at most
// `threads` threads (the calling thread included). Chunks are claimed dynamically, so the
// body must make each item's result independent of which thread runs it and in what order;
// then the output is the same for any thread count. Exceptions thrown by the body are
// rethrown (the first one) after all threads have joined.
#ifndef AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_PARALLEL_FOR_H_
#define AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_PARALLEL_FOR_H_

#include <functional>

namespace avm::sim {

void parallel_for(int count, int grain, int threads, const std::function<void(int, int)>& body);

}  // namespace avm::sim

#endif  // AVM_PLUGINS_SOURCES_GARAGE_SIM_SIM_PARALLEL_FOR_H_
