// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/avm/lut_stitcher/span_sampler.h"

#include <algorithm>
#include <cstddef>
#include <cstring>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define AVM_STITCH_X86 1
#endif

namespace avm::stitch {
namespace {

inline void sample_one(const uint8_t* image, int32_t stride, uint32_t xy, uint8_t frac,
                       int32_t gain_q8, uint8_t* dst) {
  const uint8_t* p = image + static_cast<size_t>(xy >> 16) * static_cast<size_t>(stride) +
                     static_cast<size_t>(xy & 0xFFFFu) * 3;
  const int32_t fx = frac & 15;
  const int32_t fy = frac >> 4;
  const int32_t wt = (16 - fy) * gain_q8;
  const int32_t wb = fy * gain_q8;
  for (int c = 0; c < 3; ++c) {
    const int32_t top = p[c] * (16 - fx) + p[c + 3] * fx;
    const int32_t bottom = p[stride + c] * (16 - fx) + p[stride + c + 3] * fx;
    dst[c] = static_cast<uint8_t>(std::min(255, (top * wt + bottom * wb + (1 << 15)) >> 16));
  }
}

#ifdef AVM_STITCH_X86
__attribute__((target("ssse3"))) void sample_span_ssse3(const uint8_t* image, int32_t stride,
                                                        uint32_t tail_xy, const uint32_t* xy,
                                                        const uint8_t* frac, int32_t count,
                                                        int32_t gain_q8, uint8_t* dst) {
  // Bytes [B0 G0 R0 B1 G1 R1 . .] of the top row (low half) and bottom row (high half) into
  // pairs (B0 B1)(G0 G1)(R0 R1) for maddubs with (16 - fx, fx).
  const __m128i pairs = _mm_setr_epi8(0, 3, 1, 4, 2, 5, -1, -1, 8, 11, 9, 12, 10, 13, -1, -1);
  __m128i h_weights[16];
  __m128i v_weights[16];
  for (int f = 0; f < 16; ++f) {
    h_weights[f] = _mm_set1_epi16(static_cast<int16_t>((f << 8) | (16 - f)));
    const int32_t wt = (16 - f) * gain_q8;
    const int32_t wb = f * gain_q8;
    v_weights[f] = _mm_set1_epi32(
        static_cast<int32_t>((static_cast<uint32_t>(wb) << 16) | static_cast<uint32_t>(wt)));
  }
  const __m128i round = _mm_set1_epi32(1 << 15);
  for (int32_t i = 0; i < count; ++i, dst += 3) {
    if (xy[i] >= tail_xy) {  // an 8-byte load of the last row would pass the image's end
      sample_one(image, stride, xy[i], frac[i], gain_q8, dst);
      continue;
    }
    const uint8_t* p = image + static_cast<size_t>(xy[i] >> 16) * static_cast<size_t>(stride) +
                       static_cast<size_t>(xy[i] & 0xFFFFu) * 3;
    const __m128i rows =
        _mm_unpacklo_epi64(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)),
                           _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p + stride)));
    // 16-bit: [Bt Gt Rt 0 Bb Gb Rb 0], each <= 4080.
    const __m128i h = _mm_maddubs_epi16(_mm_shuffle_epi8(rows, pairs), h_weights[frac[i] & 15]);
    // [Bt Bb Gt Gb Rt Rb 0 0] -> 32-bit sums with (wt, wb).
    const __m128i tb = _mm_unpacklo_epi16(h, _mm_srli_si128(h, 8));
    const __m128i v =
        _mm_srli_epi32(_mm_add_epi32(_mm_madd_epi16(tb, v_weights[frac[i] >> 4]), round), 16);
    const __m128i packed = _mm_packus_epi16(_mm_packs_epi32(v, v), _mm_setzero_si128());
    const uint32_t bgr = static_cast<uint32_t>(_mm_cvtsi128_si32(packed));
    std::memcpy(dst, &bgr, 2);
    dst[2] = static_cast<uint8_t>(bgr >> 16);
  }
}
#endif

}  // namespace

void sample_span_scalar(const uint8_t* image, int32_t stride, const uint32_t* xy,
                        const uint8_t* frac, int32_t count, int32_t gain_q8, uint8_t* dst) {
  for (int32_t i = 0; i < count; ++i, dst += 3) {
    sample_one(image, stride, xy[i], frac[i], gain_q8, dst);
  }
}

bool span_sampler_is_simd() {
#ifdef AVM_STITCH_X86
  return __builtin_cpu_supports("ssse3");
#else
  return false;
#endif
}

void sample_span(const uint8_t* image, int32_t stride, int32_t width, int32_t height,
                 const uint32_t* xy, const uint8_t* frac, int32_t count, int32_t gain_q8,
                 uint8_t* dst) {
  gain_q8 = std::clamp(gain_q8, 0, 1024);
#ifdef AVM_STITCH_X86
  if (__builtin_cpu_supports("ssse3")) {
    const uint32_t tail_xy =
        static_cast<uint32_t>(height - 2) << 16 | static_cast<uint32_t>(std::max(0, width - 3));
    sample_span_ssse3(image, stride, tail_xy, xy, frac, count, gain_q8, dst);
    return;
  }
#endif
  (void)width;
  (void)height;
  sample_span_scalar(image, stride, xy, frac, count, gain_q8, dst);
}

}  // namespace avm::stitch
