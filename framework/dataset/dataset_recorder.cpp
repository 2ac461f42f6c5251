// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/dataset/dataset_recorder.h"

#include <memory>
#include <utility>

namespace avm::dataset {

using runtime::Sensor;

DatasetRecorder::DatasetRecorder(DatasetWriter* writer, std::vector<std::string> camera_names,
                                 RecorderOptions options)
    : writer_(writer), options_(std::move(options)) {
  preview_.camera_names = std::move(camera_names);
}

void DatasetRecorder::consume(const runtime::SensorEvent& event) {
  const bool frame = event.sensor == options_.frame_sensor;
  if (cut_ns_ && (event.stamp_ns > *cut_ns_ || frame)) {
    ++cut_events_;
    return;
  }
  writer_->write(event);
  if (frame && frames_ == options_.preview_frame) {
    preview_.stamp_ns = event.stamp_ns;
    capturing_ = true;
  }
  // The frame's BEV and truth images share its stamp and follow it in dispatch order.
  capturing_ = capturing_ && event.stamp_ns == preview_.stamp_ns;
  if (capturing_) {
    switch (event.sensor) {
      case Sensor::kCameras:
        preview_.cameras = event.images;
        break;
      case Sensor::kBev:
        preview_.bev = event.images.at(0);
        break;
      case Sensor::kTruthImages:
        preview_.labels = event.images.at(AVM_TRUTH_LABELS);
        preview_.flare_free = event.images.at(AVM_TRUTH_FLARE_FREE_BEV);
        break;
      default:
        break;
    }
  }
  if (!frame) {
    return;
  }
  ++frames_;
  if (options_.on_frame) {
    options_.on_frame(frames_, *writer_);
  }
  if (options_.max_frames > 0 && frames_ == options_.max_frames) {
    cut_ns_ = event.stamp_ns;
  }
}

runtime::EventSource DatasetRecorder::limit(runtime::EventSource source) const {
  if (options_.max_frames <= 0) {
    return source;
  }
  struct State {
    int64_t frames = 0;
    std::optional<int64_t> last_frame_ns;
    bool done = false;
  };
  auto state = std::make_shared<State>();
  return [source = std::move(source), state, options = options_](runtime::SensorEvent* event) {
    if (state->done || !source(event)) {
      return false;
    }
    if (state->frames >= options.max_frames &&
        event->stamp_ns > *state->last_frame_ns + options.stop_after_ns) {
      state->done = true;
      return false;
    }
    if (event->sensor == options.frame_sensor && state->frames < options.max_frames) {
      ++state->frames;
      state->last_frame_ns = event->stamp_ns;
    }
    return true;
  };
}

}  // namespace avm::dataset
