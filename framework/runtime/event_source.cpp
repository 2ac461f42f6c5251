// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/runtime/event_source.h"

namespace avm::runtime {

EventSource sdk_event_source(const sdk::Source& source) {
  return [source](SensorEvent* event) {
    avm_source_event view{};
    if (!source.next(&view)) {
      return false;
    }
    copy_event(view, event);
    return true;
  };
}

}  // namespace avm::runtime
