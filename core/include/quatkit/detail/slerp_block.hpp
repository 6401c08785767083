// quatkit/detail/slerp_block.hpp — the vectorizable slerp behind
// `slerp_pairs` (batch.hpp).  Internal: the public API is slerp_pairs.
//
// The scalar slerp (slerp.hpp) calls atan2, sin and cos per element; libm
// calls do not vectorize, and they cost 15–40 ns.  Here the same formula,
//     q(t) = cos φ · (a+b)/‖a+b‖ + sin φ/‖b−a‖ · (b−a),   φ = (2t−1)·θ/2,
// θ/2 = atan(‖b−a‖/‖a+b‖), is evaluated with polynomials only, so a plain
// loop over structure-of-arrays blocks is vectorized by the compiler:
//  - atan: the ratio r ∈ [0, 1] (the shortest arc makes ‖b−a‖ ≤ ‖a+b‖) is
//    reduced about 0, π/8 or π/4 by atan r = c + atan((r − tan c)/(1 + r tan c)),
//    chosen by selects, to |u| ≤ tan(π/16), where its Taylor series converges
//    fast (12 terms for double, 5 for float);
//  - sin φ and cos φ: |φ| ≤ π/4 for t ∈ [0, 1], Taylor series (9 / 10 terms
//    for double, 5 / 6 for float), no range reduction;
//  - sin φ/‖b−a‖ = (2t−1)·(atan r / r)·(sin φ / φ)/‖a+b‖, so θ → 0 divides by
//    nothing small: identical and nearly identical pairs need no branch;
//  - square roots are Newton reciprocal square roots (slerp_block_rsqrt),
//    except in WebAssembly, which has no errno: there the root instruction
//    and a division, 1.2x faster (bench/notes.md), correctly rounded;
//  - the shortest-arc flip of b is a select of ±1/‖b‖.
// Elements outside that domain — t outside (0, 1) or NaN, an input whose
// squared norm is zero, subnormal, huge or not finite — are recomputed with
// the scalar slerp, so their results (extrapolation, the identity fallback,
// NaN propagation, the endpoints t = 0 and 1 bitwise) are exactly the scalar ones.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "../quaternion.hpp"
#include "../slerp.hpp"

namespace quatkit {
namespace detail {

/// The scalar types with tuned series; others (long double) use the scalar slerp.
template <class T> constexpr bool slerp_block_supported = std::is_same_v<T, float> || std::is_same_v<T, double>;

/// Series lengths for float and double (truncation below 1e-8 and 1e-18
/// relative on the reduced ranges).
template <class T> struct slerp_block_terms;
template <> struct slerp_block_terms<float> {
  static constexpr int atan = 5, sin = 5, cos = 6;
};
template <> struct slerp_block_terms<double> {
  static constexpr int atan = 12, sin = 9, cos = 10;
};

constexpr double slerp_block_factorial(int n) noexcept { return n <= 1 ? 1.0 : n * slerp_block_factorial(n - 1); }

/// The coefficients c_k = (−1)^k / denominator(k), k < K, of one series:
/// computed in double at compile time (exact integer denominators, so each is
/// correctly rounded) and rounded once to T.
enum class slerp_block_kind { atanc, sinc, cos };
template <class T, slerp_block_kind S, int K> struct slerp_block_coefficients {
  T c[K];
  constexpr slerp_block_coefficients() noexcept : c{} {
    for (int k = 0; k < K; ++k) {
      const double denom = S == slerp_block_kind::atanc ? 2.0 * k + 1
                           : S == slerp_block_kind::sinc ? slerp_block_factorial(2 * k + 1)
                                                         : slerp_block_factorial(2 * k);
      c[k] = static_cast<T>((k % 2 == 0 ? 1.0 : -1.0) / denom);
    }
  }
};

/// Σ_{k<K} c_k x^k by Horner, with constant coefficients:
/// (…(c_{K−1} x + c_{K−2}) x + …) x + c_0, written out by the template (so the
/// loop over elements around it is straight-line code that vectorizes with
/// loop unrolling off, as the WebAssembly build compiles it).
template <class T, slerp_block_kind S, int K, int k = 0> inline T slerp_block_series(T x) noexcept {
  static constexpr slerp_block_coefficients<T, S, K> p{};
  if constexpr (k == K - 1) {
    return p.c[K - 1];
  } else {
    return slerp_block_series<T, S, K, k + 1>(x) * x + p.c[k];
  }
}

/// atan(u)/u for |u| ≤ tan(π/16), in u².
template <class T> T slerp_block_atanc(T u2) noexcept {
  return slerp_block_series<T, slerp_block_kind::atanc, slerp_block_terms<T>::atan>(u2);
}
/// sin(x)/x for |x| ≤ π/4, in x².
template <class T> T slerp_block_sinc(T x2) noexcept {
  return slerp_block_series<T, slerp_block_kind::sinc, slerp_block_terms<T>::sin>(x2);
}
/// cos(x) for |x| ≤ π/4, in x².
template <class T> T slerp_block_cos(T x2) noexcept {
  return slerp_block_series<T, slerp_block_kind::cos, slerp_block_terms<T>::cos>(x2);
}

/// 1/√x for normal x > 0 to ~1 ulp, with no libm call: std::sqrt keeps a
/// loop scalar wherever errno is on (GCC's and Clang's default on Linux), as
/// it may call libm to set errno.  The classic bit-level first guess (within
/// 3.5 %), then Newton steps, each squaring the relative error (3 steps for
/// float, 4 for double; written out, as the series above).  x = 0 gives a
/// large finite value, so 0 · (1/√0) = 0.
template <class T> T slerp_block_rsqrt(T x) noexcept {
#if defined(__wasm__)
  return T(1) / std::sqrt(x);  // x = 0 gives inf, only for elements flagged for the scalar slerp
#else
  using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  constexpr U magic = sizeof(T) == 4 ? U(0x5F375A86u) : U(0x5FE6EB50C7B537A9ull);
  U bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = magic - (bits >> 1);
  T y;
  std::memcpy(&y, &bits, sizeof y);
  const T half_x = T(0.5) * x;
  y = y * (T(1.5) - half_x * y * y);
  y = y * (T(1.5) - half_x * y * y);
  y = y * (T(1.5) - half_x * y * y);
  if constexpr (sizeof(T) == 8) y = y * (T(1.5) - half_x * y * y);
  return y;
#endif
}
/// √x for x ≥ 0: x · (1/√x), which is 0 for x = 0; in WebAssembly the root itself.
template <class T> T slerp_block_sqrt(T x) noexcept {
#if defined(__wasm__)
  return std::sqrt(x);
#else
  return x * slerp_block_rsqrt(x);
#endif
}

/// Four components (w, x, y, z) of one lane of a block loop.
template <class T> struct slerp_block_four {
  T w, x, y, z;
};

/// The end of every polynomial slerp (slerp_block_compute here, the keyframe
/// track's samples in keyframe_track.hpp): q = km·m + kd·d, renormalized.
/// ‖q‖² = 1 + ε with |ε| a few ulp: one Newton step from 1, (3 − ‖q‖²)/2, is
/// 1/‖q‖ to O(ε²), so the result is unit to ~1 ulp.  Always inlined under
/// Clang: at -Oz it would otherwise call it from the loops (0.7 KB more in a
/// wasm object, measured); GCC inlines it by itself.
template <class T>
#if defined(__clang__)
__attribute__((always_inline))
#endif
inline slerp_block_four<T> slerp_block_combine(T km, const slerp_block_four<T>& m, T kd, const slerp_block_four<T>& d) noexcept {
  const T q0 = km * m.w + kd * d.w, q1 = km * m.x + kd * d.x, q2 = km * m.y + kd * d.y, q3 = km * m.z + kd * d.z;
  const T kq = (T(3) - (q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3)) * T(0.5);
  return {q0 * kq, q1 * kq, q2 * kq, q3 * kq};
}

/// Elements per block: the structure-of-arrays scratch of one block (14
/// arrays) stays in L1, and the loop over it is long enough to vectorize.
constexpr std::size_t slerp_block_size = 256;

/// One block in structure-of-arrays form: the inputs, the results and which
/// elements the scalar slerp must redo.  Members of one object, so the
/// compiler sees that the arrays do not overlap and vectorizes the loop over them.
template <class T> struct slerp_block_data {
  // The flags are integers of T's width: an OR reduction needs no reassociation
  // of floating-point adds (which Clang, unlike GCC, will not vectorize).
  using flag = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  T aw[slerp_block_size], ax[slerp_block_size], ay[slerp_block_size], az[slerp_block_size];
  T bw[slerp_block_size], bx[slerp_block_size], by[slerp_block_size], bz[slerp_block_size];
  T tt[slerp_block_size];
  T ow[slerp_block_size], ox[slerp_block_size], oy[slerp_block_size], oz[slerp_block_size];
  T kd0[slerp_block_size];  // an intermediate of slerp_block_compute
  flag bad[slerp_block_size];
};

/// The polynomial slerp of the first m ≤ slerp_block_size elements of a
/// block; returns non-zero if some element is flagged for the scalar slerp.
/// Independent of the component order, so one copy serves both orders and
/// both forms of t (the gathers and scatters around it are the small part).
///
/// In five loops over the block, each a stage of the one formula: per
/// element it is one long chain of dependent operations (four roots,
/// three Horner series: in WebAssembly ~450 cycles of latency for ~130 of
/// arithmetic per vector), which the processor overlaps across elements only
/// as far as its reorder window reaches — one iteration of a single loop
/// filled it.  Short stages overlap several elements each (in wasm 1.6x
/// faster, bench/notes.md).  The stages pass their intermediates through the
/// output arrays and `kd0`, and recompute the cheap normalized inputs and
/// their sum and difference where needed: each value is computed by the same
/// operations as in one loop, so the results are unchanged.
template <class T> typename slerp_block_data<T>::flag slerp_block_compute(slerp_block_data<T>& s, std::size_t m) noexcept {
  using flag = typename slerp_block_data<T>::flag;
  constexpr T tiny = std::numeric_limits<T>::min(), huge = std::numeric_limits<T>::max();
  // tan(π/16), tan(3π/16): where the atan reduction switches centre; tan(π/8) = √2 − 1.
  constexpr T switch1 = T(0.19891236737965800691), switch2 = T(0.66817863791929891999);
  constexpr T tan_pi8 = T(0.41421356237309504880), pi8 = T(0.39269908169872415481), pi4 = T(0.78539816339744830962);
  flag any_bad = 0;
  // 1: the inputs' normalizing factors, ka into ow and kb (with the shortest arc's sign) into ox.
  for (std::size_t i = 0; i < m; ++i) {
    const T t = s.tt[i];
    const T aw = s.aw[i], ax = s.ax[i], ay = s.ay[i], az = s.az[i];
    const T bw = s.bw[i], bx = s.bx[i], by = s.by[i], bz = s.bz[i];
    const T sa = aw * aw + ax * ax + ay * ay + az * az;
    const T sb = bw * bw + bx * bx + by * by + bz * bz;
    const T ka = slerp_block_rsqrt(sa), kb0 = slerp_block_rsqrt(sb);
    const T a0 = aw * ka, a1 = ax * ka, a2 = ay * ka, a3 = az * ka;
    s.ow[i] = ka;
    s.ox[i] = a0 * bw + a1 * bx + a2 * by + a3 * bz < 0 ? -kb0 : kb0;  // the shortest arc
    // Strictly inside (0, 1): the endpoints go to the scalar path, which returns them bitwise.
    const bool fast = (sa >= tiny) & (sa <= huge) & (sb >= tiny) & (sb <= huge) & (t > 0) & (t < 1);
    s.bad[i] = fast ? flag(0) : flag(1);
    any_bad |= s.bad[i];
  }
  // 2: 1/‖a+b‖ into oy, r = tan(θ/2) ∈ [0, 1] into oz.
  for (std::size_t i = 0; i < m; ++i) {
    const T ka = s.ow[i], kb = s.ox[i];
    const T a0 = s.aw[i] * ka, a1 = s.ax[i] * ka, a2 = s.ay[i] * ka, a3 = s.az[i] * ka;
    const T b0 = s.bw[i] * kb, b1 = s.bx[i] * kb, b2 = s.by[i] * kb, b3 = s.bz[i] * kb;
    const T s0 = a0 + b0, s1 = a1 + b1, s2 = a2 + b2, s3 = a3 + b3;
    const T d0 = b0 - a0, d1 = b1 - a1, d2 = b2 - a2, d3 = b3 - a3;
    const T ss = s0 * s0 + s1 * s1 + s2 * s2 + s3 * s3;  // ‖a+b‖² ∈ [2, 4] on the shortest arc
    const T dd = d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3;  // ‖b−a‖² ∈ [0, 2]
    const T inv_ns = slerp_block_rsqrt(ss);
    s.oy[i] = inv_ns;
    s.oz[i] = slerp_block_sqrt(dd) * inv_ns;  // dd = 0 gives 0
  }
  // 3: φ = (t − ½)θ into oz, (2t − 1)·atan(r)/r into kd0.
  for (std::size_t i = 0; i < m; ++i) {
    const T r = s.oz[i];
    const T tc = r > switch2 ? T(1) : r > switch1 ? tan_pi8 : T(0);
    const T c = r > switch2 ? pi4 : r > switch1 ? pi8 : T(0);
    const T u = (r - tc) / (T(1) + r * tc);
    const T pu = slerp_block_atanc(u * u);
    const T h = c + u * pu;                       // θ/2
    const T h_over_r = r > switch1 ? h / r : pu;  // atan(r)/r (below switch1, u = r): no 0/0 at r = 0
    const T tau = 2 * s.tt[i] - 1;
    s.oz[i] = tau * h;  // |φ| ≤ π/4
    s.kd0[i] = tau * h_over_r;
  }
  // 4: the factors of a+b (cos φ/‖a+b‖, into oy) and of b−a (sin φ/‖b−a‖, into oz).
  for (std::size_t i = 0; i < m; ++i) {
    const T inv_ns = s.oy[i], phi = s.oz[i];
    const T phi2 = phi * phi;
    s.oy[i] = slerp_block_cos(phi2) * inv_ns;
    s.oz[i] = s.kd0[i] * slerp_block_sinc(phi2) * inv_ns;
  }
  // 5: q = km (a+b) + kd (b−a), normalized.
  for (std::size_t i = 0; i < m; ++i) {
    const T ka = s.ow[i], kb = s.ox[i], km = s.oy[i], kd = s.oz[i];
    const T a0 = s.aw[i] * ka, a1 = s.ax[i] * ka, a2 = s.ay[i] * ka, a3 = s.az[i] * ka;
    const T b0 = s.bw[i] * kb, b1 = s.bx[i] * kb, b2 = s.by[i] * kb, b3 = s.bz[i] * kb;
    const T s0 = a0 + b0, s1 = a1 + b1, s2 = a2 + b2, s3 = a3 + b3;
    const T d0 = b0 - a0, d1 = b1 - a1, d2 = b2 - a2, d3 = b3 - a3;
    const slerp_block_four<T> q = slerp_block_combine(km, {s0, s1, s2, s3}, kd, {d0, d1, d2, d3});
    s.ow[i] = q.w;
    s.ox[i] = q.x;
    s.oy[i] = q.y;
    s.oz[i] = q.z;
  }
  return any_bad;
}

/// out[i] = slerp(a[i], b[i], t[i · t_stride], arc::shortest) for i < n, in
/// blocks: t_stride 1 for one parameter per pair, 0 for one for all (one
/// copy of the code for both).  Layout L as in batch.hpp.
template <class L, class T>
void slerp_blocks(const T* a, const T* b, const T* t, std::size_t t_stride, T* out, std::size_t n) noexcept {
  constexpr std::size_t B = slerp_block_size;
  slerp_block_data<T> s;
  for (std::size_t base = 0; base < n; base += B) {
    const std::size_t m = n - base < B ? n - base : B;
    const T* pa = a + 4 * base;
    const T* pb = b + 4 * base;
    for (std::size_t i = 0; i < m; ++i) {
      s.aw[i] = pa[4 * i + L::iw];
      s.ax[i] = pa[4 * i + L::ix];
      s.ay[i] = pa[4 * i + L::iy];
      s.az[i] = pa[4 * i + L::iz];
      s.bw[i] = pb[4 * i + L::iw];
      s.bx[i] = pb[4 * i + L::ix];
      s.by[i] = pb[4 * i + L::iy];
      s.bz[i] = pb[4 * i + L::iz];
      s.tt[i] = t[(base + i) * t_stride];
    }
    const bool any_bad = slerp_block_compute(s, m) != 0;
    T* po = out + 4 * base;
    for (std::size_t i = 0; i < m; ++i) {
      po[4 * i + L::iw] = s.ow[i];
      po[4 * i + L::ix] = s.ox[i];
      po[4 * i + L::iy] = s.oy[i];
      po[4 * i + L::iz] = s.oz[i];
    }
    if (!any_bad) continue;
    // From the block's copies of the inputs: out may be a or b, already overwritten.
    for (std::size_t i = 0; i < m; ++i) {
      if (s.bad[i] == 0) continue;
      const quaternion<T> qa = quaternion<T>::from_wxyz(s.aw[i], s.ax[i], s.ay[i], s.az[i]);
      const quaternion<T> qb = quaternion<T>::from_wxyz(s.bw[i], s.bx[i], s.by[i], s.bz[i]);
      L::store(po + 4 * i, quatkit::slerp(qa, qb, s.tt[i], arc::shortest));
    }
  }
}

}  // namespace detail
}  // namespace quatkit
