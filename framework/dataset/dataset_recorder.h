// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// DatasetRecorder: the consumer of `avm-slam simulate`'s offline run. It writes every
// dispatched event into a DatasetWriter, keeps a copy of one frame's images for the preview
// strip, and, with max_frames, cuts the dataset after that many image frames (camera sets, or
// BEV frames when the source has no cameras): every other sensor is kept up to and including
// the last frame's stamp, nothing after it.
//
// limit() wraps the source so that reading stops soon after the cut instead of running the
// source to its end: once max_frames frames have been read, at the first event more than
// `stop_after_ns` of data time after the last of them (the reorder window: anything later
// cannot be dispatched before the cut).
//
// Thread-safety: none; the executor's thread only.
#ifndef AVM_FRAMEWORK_DATASET_DATASET_RECORDER_H_
#define AVM_FRAMEWORK_DATASET_DATASET_RECORDER_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "framework/dataset/dataset_writer.h"
#include "framework/dataset/preview_strip.h"
#include "framework/runtime/event_source.h"

namespace avm::dataset {

struct RecorderOptions {
  runtime::Sensor frame_sensor = runtime::Sensor::kCameras;  // what counts as an image frame
  int64_t max_frames = 0;                                    // image frames to keep; 0 = all
  int64_t preview_frame = 0;            // index (from 0) of the frame the preview shows; -1 = none
  int64_t stop_after_ns = 100'000'000;  // [ns] see limit()
  // Called after each image frame is written.
  std::function<void(int64_t frames, const DatasetWriter& writer)> on_frame;
};

class DatasetRecorder final : public runtime::EventConsumer {
 public:
  // `writer` must outlive the recorder.
  DatasetRecorder(DatasetWriter* writer, std::vector<std::string> camera_names,
                  RecorderOptions options);

  void consume(const runtime::SensorEvent& event) override;
  runtime::EventSource limit(runtime::EventSource source) const;

  int64_t frames() const { return frames_; }
  // Events not written because they came after the cut.
  int64_t cut_events() const { return cut_events_; }
  const PreviewFrame& preview() const { return preview_; }

 private:
  DatasetWriter* writer_;
  RecorderOptions options_;
  int64_t frames_ = 0;
  std::optional<int64_t> cut_ns_;  // stamp of the last frame kept, once max_frames are written
  int64_t cut_events_ = 0;
  PreviewFrame preview_;
  bool capturing_ = false;
};

}  // namespace avm::dataset

#endif  // AVM_FRAMEWORK_DATASET_DATASET_RECORDER_H_
