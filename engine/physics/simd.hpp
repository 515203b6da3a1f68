// AVX-512 helpers of the hot loops (doc/numerics.md, "The hot loops"). The
// loops that use them also have a plain form, which runs their tails and all
// of them on machines without these extensions.
#pragma once

#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512DQ__)
#define BEDLOAD_AVX512 1
#include <immintrin.h>

namespace bedload {

// a[k[0]], ..., a[k[7]] as one vector. Loaded one by one: the Zen 5 we
// measure on runs these eight loads faster than the AVX-512 gather
// instruction (a scan with gathers was 30 % slower than the scalar one, this
// one is faster).
inline __m512d load8(const double* a, const int* k) {
  const __m128d p0 = _mm_loadh_pd(_mm_load_sd(a + k[0]), a + k[1]);
  const __m128d p1 = _mm_loadh_pd(_mm_load_sd(a + k[2]), a + k[3]);
  const __m128d p2 = _mm_loadh_pd(_mm_load_sd(a + k[4]), a + k[5]);
  const __m128d p3 = _mm_loadh_pd(_mm_load_sd(a + k[6]), a + k[7]);
  const __m256d lo = _mm256_insertf128_pd(_mm256_zextpd128_pd256(p0), p1, 1);
  const __m256d hi = _mm256_insertf128_pd(_mm256_zextpd128_pd256(p2), p3, 1);
  return _mm512_maskz_insertf64x4(0xFF, _mm512_castpd256_pd512(lo), hi,
                                  1);  // maskz: GCC 12 warns on the plain form
}

// a[k[0]], ..., a[k[7]] for each array a. When the eight k lie within
// kWindow (16 or 32) elements from k[0], as kWindow / 8 contiguous loads and
// permutes (the same values); otherwise as load8. Pays where the k increase
// slowly: a list's own pebbles i.
template <int kWindow, int kArrays>
inline void load8_increasing(const double* const (&a)[kArrays], const int* k, int n,
                             __m512d (&out)[kArrays]) {
  static_assert(kWindow == 16 || kWindow == 32);
  const int k0 = k[0];
  const __m256i offset = _mm256_sub_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(k)),
                                          _mm256_set1_epi32(k0));
  // unsigned: an index below k[0] is out of the window too
  if (_mm256_cmplt_epu32_mask(offset, _mm256_set1_epi32(kWindow)) == 0xFF && k0 + kWindow <= n) {
    const __m512i lane = _mm512_maskz_cvtepi32_epi64(0xFF, offset);
    if constexpr (kWindow == 16) {
      for (int q = 0; q < kArrays; ++q)
        out[q] = _mm512_permutex2var_pd(_mm512_loadu_pd(a[q] + k0), lane,
                                        _mm512_loadu_pd(a[q] + k0 + 8));
    } else {
      const __mmask8 upper = _mm512_test_epi64_mask(lane, _mm512_set1_epi64(16));
      for (int q = 0; q < kArrays; ++q) {
        const __m512d lo = _mm512_permutex2var_pd(_mm512_loadu_pd(a[q] + k0), lane,
                                                  _mm512_loadu_pd(a[q] + k0 + 8));
        const __m512d hi = _mm512_permutex2var_pd(_mm512_loadu_pd(a[q] + k0 + 16), lane,
                                                  _mm512_loadu_pd(a[q] + k0 + 24));
        out[q] = _mm512_mask_blend_pd(upper, lo, hi);
      }
    }
  } else {
    for (int q = 0; q < kArrays; ++q) out[q] = load8(a[q], k);
  }
}

}  // namespace bedload

#endif
