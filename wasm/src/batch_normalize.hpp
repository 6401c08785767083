// quatkit::normalize (core batch.hpp), the kernel the wasm export of
// batch.cpp runs.  In the simd build, written with wasm SIMD: the core's
// vector path is x86's (detail/lane_sqrt.hpp), and clang's own loop stays
// scalar, one root and one division per element (normalized's branch to its
// rare path), which bound it: 6.1 ns per double in the package in Node.
// Here two doubles' (four floats') squared norms sit side by side in one
// register — the components transposed by shuffles and summed in
// squared_norm's order w, x, y, z — for one root and one division, then each
// quaternion is multiplied by its own factor: `normalized`'s common path
// operation for operation, so the results are the core's bit for bit
// (tests/wasm/native_agreement.test.js; batch_simd.test.js: the SIMD
// build equals the scalar build).  A group with a squared norm outside the
// normal range (zero, tiny, huge, NaN, inf) takes `normalized` element by
// element.  Every load of a group comes before its stores, so in place works.
#pragma once

#include <cstddef>
#include <limits>

#include <quatkit/batch.hpp>

#ifdef __wasm_simd128__
#include <wasm_simd128.h>
#endif

namespace quatkit_wasm {

#ifdef __wasm_simd128__
/// `normalized` of group element by element (its rare path), from memory not yet written.
template <class L, class T> void normalize_each(const T* in, T* out, std::size_t count) noexcept {
  for (std::size_t j = 0; j < count; ++j) L::store(out + 4 * j, quatkit::normalized(L::load(in + 4 * j)));
}

/// Lanes of `s2` (squared norms) all in normalized's common range [min, max] (false for NaN).
template <class T> bool all_common(v128_t s2) noexcept {
  constexpr T lo = std::numeric_limits<T>::min(), hi = std::numeric_limits<T>::max();
  if constexpr (sizeof(T) == 4) {
    return wasm_i32x4_all_true(wasm_v128_and(wasm_f32x4_ge(s2, wasm_f32x4_splat(lo)), wasm_f32x4_le(s2, wasm_f32x4_splat(hi))));
  } else {
    return wasm_i64x2_all_true(wasm_v128_and(wasm_f64x2_ge(s2, wasm_f64x2_splat(lo)), wasm_f64x2_le(s2, wasm_f64x2_splat(hi))));
  }
}

template <class L, class T> void normalize_simd(const T* in, T* out, std::size_t n) noexcept {
  std::size_t i = 0;
  if constexpr (sizeof(T) == 8) {
    // Slot s of quaternions 0 and 1 (each two v128: slots 0 1, then 2 3) in one register.
    for (; i + 2 <= n; i += 2) {
      const T* p = in + 4 * i;
      const v128_t lo0 = wasm_v128_load(p), hi0 = wasm_v128_load(p + 2), lo1 = wasm_v128_load(p + 4), hi1 = wasm_v128_load(p + 6);
      const v128_t slot[4] = {wasm_i64x2_shuffle(lo0, lo1, 0, 2), wasm_i64x2_shuffle(lo0, lo1, 1, 3),
                              wasm_i64x2_shuffle(hi0, hi1, 0, 2), wasm_i64x2_shuffle(hi0, hi1, 1, 3)};
      const v128_t w = slot[L::iw], x = slot[L::ix], y = slot[L::iy], z = slot[L::iz];
      const v128_t s2 = wasm_f64x2_add(wasm_f64x2_add(wasm_f64x2_add(wasm_f64x2_mul(w, w), wasm_f64x2_mul(x, x)), wasm_f64x2_mul(y, y)),
                                       wasm_f64x2_mul(z, z));
      if (!all_common<T>(s2)) {
        normalize_each<L>(p, out + 4 * i, 2);
        continue;
      }
      const v128_t k = wasm_f64x2_div(wasm_f64x2_splat(1), wasm_f64x2_sqrt(s2));
      const v128_t k0 = wasm_i64x2_shuffle(k, k, 0, 0), k1 = wasm_i64x2_shuffle(k, k, 1, 1);
      T* o = out + 4 * i;
      wasm_v128_store(o, wasm_f64x2_mul(lo0, k0));
      wasm_v128_store(o + 2, wasm_f64x2_mul(hi0, k0));
      wasm_v128_store(o + 4, wasm_f64x2_mul(lo1, k1));
      wasm_v128_store(o + 6, wasm_f64x2_mul(hi1, k1));
    }
  } else {
    // Slot s of quaternions 0 … 3 in one register: a 4×4 transpose.
    for (; i + 4 <= n; i += 4) {
      const T* p = in + 4 * i;
      const v128_t q0 = wasm_v128_load(p), q1 = wasm_v128_load(p + 4), q2 = wasm_v128_load(p + 8), q3 = wasm_v128_load(p + 12);
      const v128_t t0 = wasm_i32x4_shuffle(q0, q1, 0, 4, 1, 5), t1 = wasm_i32x4_shuffle(q0, q1, 2, 6, 3, 7);
      const v128_t t2 = wasm_i32x4_shuffle(q2, q3, 0, 4, 1, 5), t3 = wasm_i32x4_shuffle(q2, q3, 2, 6, 3, 7);
      const v128_t slot[4] = {wasm_i64x2_shuffle(t0, t2, 0, 2), wasm_i64x2_shuffle(t0, t2, 1, 3), wasm_i64x2_shuffle(t1, t3, 0, 2),
                              wasm_i64x2_shuffle(t1, t3, 1, 3)};
      const v128_t w = slot[L::iw], x = slot[L::ix], y = slot[L::iy], z = slot[L::iz];
      const v128_t s2 = wasm_f32x4_add(wasm_f32x4_add(wasm_f32x4_add(wasm_f32x4_mul(w, w), wasm_f32x4_mul(x, x)), wasm_f32x4_mul(y, y)),
                                       wasm_f32x4_mul(z, z));
      if (!all_common<T>(s2)) {
        normalize_each<L>(p, out + 4 * i, 4);
        continue;
      }
      const v128_t k = wasm_f32x4_div(wasm_f32x4_splat(1), wasm_f32x4_sqrt(s2));
      T* o = out + 4 * i;
      wasm_v128_store(o, wasm_f32x4_mul(q0, wasm_i32x4_shuffle(k, k, 0, 0, 0, 0)));
      wasm_v128_store(o + 4, wasm_f32x4_mul(q1, wasm_i32x4_shuffle(k, k, 1, 1, 1, 1)));
      wasm_v128_store(o + 8, wasm_f32x4_mul(q2, wasm_i32x4_shuffle(k, k, 2, 2, 2, 2)));
      wasm_v128_store(o + 12, wasm_f32x4_mul(q3, wasm_i32x4_shuffle(k, k, 3, 3, 3, 3)));
    }
  }
  normalize_each<L>(in + 4 * i, out + 4 * i, n - i);
}
#endif

/// out[i] = normalized(in[i]) for i < n, in the order `o` (0 wxyz, 1 xyzw): quatkit::normalize's results.
template <class T> void normalize_kernel(const T* in, T* out, std::size_t n, quatkit::component_order order) noexcept {
#ifdef __wasm_simd128__
  quatkit::detail::with_layout(order, [=](auto lay) noexcept { normalize_simd<decltype(lay)>(in, out, n); });
#else
  quatkit::normalize(in, out, n, order);
#endif
}

}  // namespace quatkit_wasm
