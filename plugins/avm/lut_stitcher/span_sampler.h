// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The stitcher's hot loop: bilinear samples of a BGR8 fisheye image at precomputed fixed-point
// positions (stitch_table.h: xy = y0 << 16 | x0, frac = fx | fy << 4 in 1/16 px), written to
// consecutive BGR8 pixels, with the camera's gain folded into the vertical weights:
//   h_r = p(x0, r) (16 - fx) + p(x0 + 1, r) fx             for rows r = y0, y0 + 1 (<= 4080)
//   out = min(255, (h_y0 wt + h_y1 wb + 2^15) >> 16)       wt = (16 - fy) g, wb = fy g
// with g = round(256 gain) in [0, 1024]. An SSSE3 kernel (chosen at run time on x86-64) and a
// portable scalar one compute exactly this, so the output does not depend on the machine.
// Allocation-free; reentrant.
#ifndef AVM_PLUGINS_AVM_LUT_STITCHER_SPAN_SAMPLER_H_
#define AVM_PLUGINS_AVM_LUT_STITCHER_SPAN_SAMPLER_H_

#include <cstdint>

namespace avm::stitch {

// The image is `width` x `height` BGR8 with `stride` bytes per row; every sample satisfies
// x0 <= width - 2, y0 <= height - 2. gain_q8 = round(256 gain), clamped to [0, 1024].
void sample_span(const uint8_t* image, int32_t stride, int32_t width, int32_t height,
                 const uint32_t* xy, const uint8_t* frac, int32_t count, int32_t gain_q8,
                 uint8_t* dst);

// The scalar kernel alone (tests compare the two).
void sample_span_scalar(const uint8_t* image, int32_t stride, const uint32_t* xy,
                        const uint8_t* frac, int32_t count, int32_t gain_q8, uint8_t* dst);

// Whether sample_span uses the SSSE3 kernel on this machine.
bool span_sampler_is_simd();

}  // namespace avm::stitch

#endif  // AVM_PLUGINS_AVM_LUT_STITCHER_SPAN_SAMPLER_H_
