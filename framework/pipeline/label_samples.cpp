// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/pipeline/label_samples.h"

#include "framework/io/png_file.h"

namespace avm::pipeline {

void LabelSamples::write_png(const std::string& relative, const avm_image_view& image) {
  io::encode_png(image, &png_);
  const std::filesystem::path path = run_->path() / relative;
  std::filesystem::create_directories(path.parent_path());
  io::write_file(path, png_.data(), png_.size());
}

void LabelSamples::on_frame(const frontend::PerceptionFrame& frame) {
  const int64_t index = frames_++;
  if (every_n_ <= 0 || index % every_n_ != 0) {
    return;
  }
  const std::string name = std::to_string(frame.stamp_ns) + ".png";
  write_png("labels/" + name, frame.labels);
  if (frame.flare_mask.data != nullptr) {
    write_png("flare_mask/" + name, frame.flare_mask);
  }
  ++written_;
  awaiting_truth_.insert(frame.stamp_ns);
}

void LabelSamples::on_truth(int64_t stamp_ns, const avm_image_view* images, size_t count) {
  const auto it = awaiting_truth_.find(stamp_ns);
  if (it == awaiting_truth_.end() || count <= AVM_TRUTH_FLARE_MASK) {
    return;
  }
  awaiting_truth_.erase(awaiting_truth_.begin(), std::next(it));  // older ones never come
  const std::string name = std::to_string(stamp_ns) + ".png";
  write_png("truth/labels/" + name, images[AVM_TRUTH_LABELS]);
  write_png("truth/flare_free/" + name, images[AVM_TRUTH_FLARE_FREE_BEV]);
  write_png("truth/flare_mask/" + name, images[AVM_TRUTH_FLARE_MASK]);
  ++truth_written_;
}

}  // namespace avm::pipeline
