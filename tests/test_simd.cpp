// The AVX-512 helpers (engine/physics/simd.hpp) against plain indexing. The hot loops
// rely on them for bit-identical results; the determinism fingerprint covers
// the loops as a whole, these cases cover the window edges one by one.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "physics/simd.hpp"

namespace {

#ifdef BEDLOAD_AVX512
using bedload::load8;
using bedload::load8_increasing;

// lane l of v
double lane_of(__m512d v, int l) {
  alignas(64) double out[8];
  _mm512_store_pd(out, v);
  return out[l];
}

template <int kWindow>
std::string window_mismatch(const std::vector<double>& a, const std::vector<double>& b,
                            const std::vector<int>& k) {
  const double* const arrays[2] = {a.data(), b.data()};
  __m512d out[2];
  load8_increasing<kWindow>(arrays, k.data(), static_cast<int>(a.size()), out);
  for (int l = 0; l < 8; ++l) {
    if (lane_of(out[0], l) != a[k[l]]) return "array 0 lane " + std::to_string(l);
    if (lane_of(out[1], l) != b[k[l]]) return "array 1 lane " + std::to_string(l);
  }
  return "";
}
#endif

TEST(Simd, WindowLoadsEqualTheIndexedElements) {
#ifndef BEDLOAD_AVX512
  GTEST_SKIP() << "built without AVX-512: the plain loops run everywhere";
#else
  const int n = 48;
  std::vector<double> a(n), b(n);
  for (int i = 0; i < n; ++i) {
    a[i] = 1.0 + i;
    b[i] = -0.5 * i - 100.0;
  }
  const std::vector<std::vector<int> > cases = {
      {3, 3, 4, 7, 9, 12, 15, 18},       // span 15: the 16 window
      {0, 1, 2, 3, 4, 5, 6, 16},         // span 16: out of the 16 window, inside the 32
      {0, 5, 16, 17, 20, 31, 31, 31},    // span 31: both halves of the 32 window
      {0, 0, 0, 0, 0, 0, 0, 32},         // span 32: load8
      {10, 9, 8, 7, 6, 5, 4, 3},         // decreasing: below k[0] is outside
      {5, 4, 6, 7, 8, 9, 10, 11},        // one below k[0]
      {12, 20, 14, 13, 15, 12, 19, 16},  // unordered within the window
      {40, 41, 42, 43, 44, 45, 46, 47},  // window past the end of the arrays: load8
      {20, 20, 20, 20, 20, 20, 20, 20},  // one pebble
  };
  for (const auto& k : cases) {
    std::string where;
    for (int v : k) where += std::to_string(v) + " ";
    EXPECT_EQ(window_mismatch<16>(a, b, k), "") << "window 16, k = " << where;
    EXPECT_EQ(window_mismatch<32>(a, b, k), "") << "window 32, k = " << where;
    for (int l = 0; l < 8; ++l) EXPECT_EQ(lane_of(load8(a.data(), k.data()), l), a[k[l]]) << where;
  }
#endif
}

}  // namespace
