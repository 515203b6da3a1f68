// Body forces: immersed weight, drag and viscous torque (Eqs. 6, 14-16).
#include "physics/body_forces.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "physics/contacts.hpp"
#include "physics/neighbors.hpp"
#include "physics/simd.hpp"

namespace bedload {

// Immersed weight (Eq. 6), drag (Eqs. 14-15), viscous torque (Eq. 16), then
// the contacts with the plane z = 0 (contacts.cpp). The fluid loop has no
// branches (it vectorises).
void body_forces(const Model& m, State& s) {
  Pebbles& b = s.peb;
  const int n = b.n;
  const double w = m.d.weight, rot = m.rot_drag;
  const DragLaw drag = m.drag;
  const FlowProfile::Lookup flow = s.flow.lookup();
  {
    const double* __restrict z = b.z.data();
    const double* __restrict px = b.px.data();
    const double* __restrict py = b.py.data();
    const double* __restrict pz = b.pz.data();
    const double* __restrict qx = b.pwx.data();
    const double* __restrict qy = b.pwy.data();
    const double* __restrict qz = b.pwz.data();
    double* __restrict fx = b.fx.data();
    double* __restrict fy = b.fy.data();
    double* __restrict fz = b.fz.data();
    double* __restrict tx = b.tx.data();
    double* __restrict ty = b.ty.data();
    double* __restrict tz = b.tz.data();
    std::uint8_t* __restrict on = b.on_bed.data();
    double* __restrict drag_x = b.drag_x.data();  // summed over steps: the momentum budget
    double* __restrict drag_c = b.drag_c.data();  // ... and the drag factor (momentum_balance.cpp)
    int i0 = 0;
#ifdef BEDLOAD_AVX512
    // by hand, for the table lookup: the compiler's version gathers, which on
    // this Zen 5 is slow (see load8); lane by lane the plain loop's arithmetic
    {
      const __m512d zero = _mm512_setzero_pd(), inv_dz = _mm512_set1_pd(flow.inv_dz),
                    s_limit = _mm512_set1_pd(flow.s_limit), stokes = _mm512_set1_pd(drag.stokes),
                    newton = _mm512_set1_pd(drag.newton), weight = _mm512_set1_pd(w),
                    minus_rot = _mm512_set1_pd(-rot), sign = _mm512_set1_pd(-0.0);
      const __m512i pad = _mm512_set1_epi64(flow.pad);
      const __m512i pick_a = _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14),
                    pick_b = _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15);
      alignas(64) long long node[8];
      for (; i0 + 8 <= n; i0 += 8) {
        const int i = i0;
        // FlowProfile::Lookup::at, lane by lane
        const __m512d zi = _mm512_loadu_pd(z + i);
        const __m512d sc = _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(zi, zero, _CMP_GT_OQ),
                                               _mm512_mul_pd(zi, inv_dz));
        const __mmask8 inside = _mm512_cmp_pd_mask(sc, s_limit, _CMP_LT_OQ);
        const __m512d s_in = _mm512_maskz_mov_pd(inside, sc);
        const __m512i k = _mm512_cvttpd_epi64(s_in);
        const __m512i idx = _mm512_mask_blend_epi64(
            inside, pad,
            _mm512_add_epi64(k, _mm512_maskz_srai_epi64(0xFF, k, FlowProfile::kShift)));
        const __m512d frac = _mm512_sub_pd(s_in, _mm512_cvtepi64_pd(k));
        _mm512_store_si512(node, idx);
        // nodes idx and idx + 1 are adjacent: one 16-byte load per pebble
        const double* tab = flow.speed;
        const __m256d q0 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(tab + node[0])),
                                                _mm_loadu_pd(tab + node[1]), 1);
        const __m256d q1 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(tab + node[2])),
                                                _mm_loadu_pd(tab + node[3]), 1);
        const __m256d q2 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(tab + node[4])),
                                                _mm_loadu_pd(tab + node[5]), 1);
        const __m256d q3 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(tab + node[6])),
                                                _mm_loadu_pd(tab + node[7]), 1);
        const __m512d lo = _mm512_maskz_insertf64x4(0xFF, _mm512_castpd256_pd512(q0), q1, 1);
        const __m512d hi = _mm512_maskz_insertf64x4(0xFF, _mm512_castpd256_pd512(q2), q3, 1);
        const __m512d a = _mm512_permutex2var_pd(lo, pick_a, hi),
                      bn = _mm512_permutex2var_pd(lo, pick_b, hi);
        const __m512d vf = _mm512_add_pd(a, _mm512_mul_pd(frac, _mm512_sub_pd(bn, a)));
        // drag_factor and the loads
        const __m512d ux = _mm512_sub_pd(vf, _mm512_loadu_pd(px + i));
        const __m512d uy = _mm512_xor_pd(_mm512_loadu_pd(py + i), sign),
                      uz = _mm512_xor_pd(_mm512_loadu_pd(pz + i), sign);
        const __m512d u2 = _mm512_add_pd(
            _mm512_add_pd(_mm512_mul_pd(ux, ux), _mm512_mul_pd(uy, uy)), _mm512_mul_pd(uz, uz));
        const __m512d c =
            _mm512_add_pd(stokes, _mm512_mul_pd(newton, _mm512_maskz_sqrt_pd(0xFF, u2)));
        const __m512d drag = _mm512_mul_pd(c, ux);
        _mm512_storeu_pd(fx + i, drag);
        _mm512_storeu_pd(drag_x + i, _mm512_add_pd(_mm512_loadu_pd(drag_x + i), drag));
        _mm512_storeu_pd(drag_c + i, _mm512_add_pd(_mm512_loadu_pd(drag_c + i), c));
        _mm512_storeu_pd(fy + i, _mm512_mul_pd(c, uy));
        _mm512_storeu_pd(fz + i, _mm512_sub_pd(_mm512_mul_pd(c, uz), weight));
        _mm512_storeu_pd(tx + i, _mm512_mul_pd(minus_rot, _mm512_loadu_pd(qx + i)));
        _mm512_storeu_pd(ty + i, _mm512_mul_pd(minus_rot, _mm512_loadu_pd(qy + i)));
        _mm512_storeu_pd(tz + i, _mm512_mul_pd(minus_rot, _mm512_loadu_pd(qz + i)));
        std::memset(on + i, 0, 8);
      }
    }
#endif
    // the rest (all of it without AVX-512), in blocks of 64: first the flow
    // speed at each pebble, one table lookup after the other, then the
    // forces. With the lookup inside it, GCC 12 left the whole loop scalar
    // (the AVX2 kernel's fluid stage took 3.4 times the AVX-512 one's);
    // apart, the forces vectorise
    constexpr int kBlock = 64;
    double flow_at[kBlock];
    for (int b0 = i0; b0 < n; b0 += kBlock) {
      const int end = std::min(n, b0 + kBlock);
      for (int i = b0; i < end; ++i) flow_at[i - b0] = flow.at(z[i]);
#pragma omp simd  // distinct arrays: no dependence between iterations
      for (int i = b0; i < end; ++i) {
        const double ux = flow_at[i - b0] - px[i], uy = -py[i], uz = -pz[i];
        const double c = drag_factor(drag, ux, uy, uz);
        const double drag = c * ux;
        fx[i] = drag;
        fy[i] = c * uy;
        fz[i] = c * uz - w;
        drag_x[i] += drag;
        drag_c[i] += c;
        tx[i] = -rot * qx[i];
        ty[i] = -rot * qy[i];
        tz[i] = -rot * qz[i];
        on[i] = 0;
      }
    }
  }
  plane_forces(m, s);
}

}  // namespace bedload
