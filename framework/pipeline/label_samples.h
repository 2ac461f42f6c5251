// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The run directory's sampled perception images (docs/run-output.md): every n-th perception
// frame's labels (labels/<stamp_ns>.png, LABEL8 as 8-bit grey) and, with a flare remover, its
// flare mask (flare_mask/<stamp_ns>.png); and, when the source streams truth images, the truth
// of the same frames (truth/labels/, truth/flare_mask/, truth/flare_free/), which only
// framework/eval reads. Keyframes do not exist yet, so "every n-th" counts perception frames.
//
// PNGs are encoded with fixed parameters (io/png_file.h): the same run gives the same bytes.
#ifndef AVM_FRAMEWORK_PIPELINE_LABEL_SAMPLES_H_
#define AVM_FRAMEWORK_PIPELINE_LABEL_SAMPLES_H_

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "avm/sdk/abi.h"
#include "framework/frontend/perception.h"
#include "framework/io/run_directory.h"

namespace avm::pipeline {

class LabelSamples {
 public:
  // every_n 0: nothing is written.
  LabelSamples(const io::RunDirectory* run, int every_n) : run_(run), every_n_(every_n) {}

  // Called for each perception frame, in order.
  void on_frame(const frontend::PerceptionFrame& frame);
  // Called for each TRUTH_IMAGES event (AVM_TRUTH_* order); writes those of sampled frames.
  void on_truth(int64_t stamp_ns, const avm_image_view* images, size_t count);

  int64_t written() const { return written_; }
  int64_t truth_written() const { return truth_written_; }

 private:
  void write_png(const std::string& relative, const avm_image_view& image);

  const io::RunDirectory* run_;
  int every_n_;
  int64_t frames_ = 0;
  int64_t written_ = 0;
  int64_t truth_written_ = 0;
  std::set<int64_t> awaiting_truth_;  // sampled stamps whose truth images have not come yet
  std::vector<uint8_t> png_;
};

}  // namespace avm::pipeline

#endif  // AVM_FRAMEWORK_PIPELINE_LABEL_SAMPLES_H_
