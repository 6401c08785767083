// quatkit/batch.hpp — kernels over contiguous arrays of quaternions, vectors
// and matrices: what the WebAssembly package calls on typed arrays in the
// wasm heap, and what the benchmarks against Eigen, GLM and gl-matrix time.
//
// Data layout.  Arrays are interleaved (array of structures): quaternion i
// occupies elements [4i, 4i + 4), vector i [3i, 3i + 3), matrix i [9i, 9i + 9)
// or [16i, 16i + 16).  The component order of the quaternions is a run-time
// argument, `component_order::wxyz` (quatkit's own storage, Eigen's
// coefficients constructor, scipy's `scalar_first=True`) or
// `component_order::xyzw` (gl-matrix, three.js, glTF buffers, GLM's storage,
// Eigen's `coeffs()`, scipy's default).  Matrices are column-major, as
// `uniformMatrix3fv` / `uniformMatrix4fv`, gl-matrix and three.js's
// `elements` store them: element m[3] of a mat3 is row 0, column 1.
//
// Semantics.  Each kernel applies a scalar quatkit function element by element
// and gives the same results: bit for bit, since it performs the same
// operations (every kernel but slerp_pairs, whose polynomial body is stated
// to a few ulp below), so the batch and scalar APIs can be mixed freely.  (Only a compiler that fuses a*b + c into an FMA in one place and
// not the other breaks this, by an ulp or so: any build with FMA contraction
// on, and GCC's vectorizer with FMA enabled even under -ffp-contract=off.)  The conventions are those of the scalar functions: Hamilton
// product, right-handed axes, active rotations of column vectors.
//
// Unit quaternions are assumed by rotate_vectors (both forms), to_mat3 and
// to_mat4 (the sheet's M_q, fast forms).  No assumption: multiply_pairs,
// normalize, and slerp_pairs, which normalizes its inputs as `slerp` does.
//
// Common contract of every kernel:
//   - n is the number of elements; n = 0 is a no-op, and then every pointer
//     may be nullptr (nothing is read or written).
//   - Pointers need only the alignment of T: a buffer offset by one scalar
//     works (no SIMD alignment is assumed).
//   - In place works: an output may be exactly the same array as an input of
//     the same shape (out == a, out == b, vectors_out == vectors_in,
//     out == in).  All inputs of element i are read into locals before
//     element i is written.  Partially overlapping arrays, or an output that
//     overlaps an input of another shape (the matrices and the quaternions,
//     the vectors and the quaternions, the per-pair t), are not supported.
//   - noexcept, no allocation, no exceptions.  NaN and infinite inputs
//     propagate exactly as in the scalar function; an out-of-range
//     `component_order` value leaves the outputs untouched.
//   - Magnitudes as in the scalar functions: normalize and slerp_pairs give
//     unit results for every finite input (tiny, subnormal, near the largest
//     value; t up to the largest value); multiply_pairs, rotate_vectors,
//     to_mat3 and to_mat4 are the raw arithmetic, finite inside the domain the
//     README's "Errors and degenerate input" states (|component| ≤ √max / 2)
//     and IEEE overflow (±inf, or NaN from inf − inf) past it.  The
//     JavaScript package scans for both and throws (wasm/src/batch.cpp).
//
// Implementation.  The layout is resolved once per call, outside the loop:
// each kernel's loop body is instantiated for both orders (`detail::layout`)
// and a switch picks one.  Loops are plain counted loops over plain arrays,
// with no virtual calls and no per-element branch on the layout, so the
// compiler can vectorize them and a later SIMD version can replace a body
// without touching the interface.  Where the compiler's own vectorization was
// measured slower than Eigen's or GLM's loops, a body holds a quaternion, eight
// matrix entries or a register of vectors in SIMD registers through GCC/Clang
// vector extensions (detail/quaternion_register.hpp, detail/interleaved3.hpp,
// detail/lane_sqrt.hpp; no flag needed, as wide as the target allows), still
// performing the scalar function's operations in its order (bench/notes.md).
#pragma once

#include <cstddef>
#include <limits>
#include <type_traits>

#include "algebra.hpp"
#include "detail/interleaved3.hpp"
#include "detail/lane_sqrt.hpp"
#include "detail/prefetch.hpp"
#include "detail/quaternion_register.hpp"
#include "detail/slerp_block.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "rotate.hpp"
#include "slerp.hpp"
#include "to_matrix.hpp"
#include "vec3.hpp"

namespace quatkit {

/// The order of the four components of each quaternion in a batch array.
enum class component_order {
  wxyz,  ///< scalar first: quatkit's storage, scipy `scalar_first=True`
  xyzw,  ///< scalar last: gl-matrix, three.js, glTF, GLM storage, scipy's default
};

namespace detail {

/// Where each component sits in a group of four, for one component order.
template <component_order O>
struct layout {
  static constexpr std::size_t iw = O == component_order::wxyz ? 0 : 3;
  static constexpr std::size_t ix = O == component_order::wxyz ? 1 : 0;
  static constexpr std::size_t iy = O == component_order::wxyz ? 2 : 1;
  static constexpr std::size_t iz = O == component_order::wxyz ? 3 : 2;

  template <class T> static constexpr quaternion<T> load(const T* p) noexcept {
    return quaternion<T>::from_wxyz(p[iw], p[ix], p[iy], p[iz]);
  }
  template <class T> static constexpr void store(T* p, const quaternion<T>& q) noexcept {
    p[iw] = q.w;
    p[ix] = q.x;
    p[iy] = q.y;
    p[iz] = q.z;
  }
};

/// Calls body(layout<O>{}) once, for the run-time order: the only branch on
/// the layout, taken before the loop.  An out-of-range order does nothing.
template <class Body> void with_layout(component_order order, Body&& body) noexcept {
  switch (order) {
    case component_order::wxyz: body(layout<component_order::wxyz>{}); return;
    case component_order::xyzw: body(layout<component_order::xyzw>{}); return;
  }
}

template <class T> constexpr vec3<T> load_vec3(const T* p) noexcept { return {p[0], p[1], p[2]}; }
template <class T> constexpr void store_vec3(T* p, const vec3<T>& v) noexcept {
  p[0] = v.x;
  p[1] = v.y;
  p[2] = v.z;
}

/// vectors_out[i] = rotation(quats[i], vectors_in[i]) for i < n, the
/// quaternions in `order`: the loop of rotate_vectors (per element) and
/// rotate_vectors_inverse (batch_algebra.hpp).
template <class T, class Rotation>
void rotate_each(const T* quats, const T* vectors_in, T* vectors_out, std::size_t n, component_order order,
                 Rotation rotation) noexcept {
  with_layout(order, [=](auto lay) noexcept {
    using L = decltype(lay);
    for (std::size_t i = 0; i < n; ++i) {
      const quaternion<T> q = L::load(quats + 4 * i);
      const vec3<T> v = load_vec3(vectors_in + 3 * i);
      store_vec3(vectors_out + 3 * i, rotation(q, v));
    }
  });
}

}  // namespace detail

/// Rotates n vectors by one quaternion: vectors_out[i] = rotate(q, vectors_in[i]),
/// v' = q v q⁻¹ in the fast form v + s t + u × t with t = 2 (u × v) (15
/// multiplies per vector, see rotate.hpp).  Bit-identical to `rotate(q, v)`.
/// Assumes ‖q‖ = 1 (for non-unit q this applies M_q, which scales and shears).
/// Arrays: 3n scalars each, (x, y, z) per vector; vectors_out == vectors_in is allowed.
/// @code
/// const quatd q = from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0));
/// const double in[6] = {1, 0, 0, 0, 2, 0};
/// double out[6];
/// rotate_vectors(q, in, out, 2);
/// for (double v : out) std::cout << std::round(v) << ' ';
/// std::cout << '\n';
/// // → 0 1 0 -2 0 0
/// @endcode
template <class T>
void rotate_vectors(const quaternion<T>& q, const T* vectors_in, T* vectors_out, std::size_t n) noexcept {
  // rotate's v + w t + u × t with t = 2 (u × v), operation for operation
  // (t as c + c, the same exact doubling).  Not (2w) c + (2u) × c with the
  // doubling hoisted out of the loop: 3 multiplies fewer, but where 2w, 2u or
  // 2c overflows it differs from rotate in which entries are infinite or NaN
  // (found by tests/fuzz/fuzz_batch).
  // (Locals: no reload of q after each store to vectors_out, which could alias it.)
  const vec3<T> u{q.x, q.y, q.z};
  const T qw = q.w;
  std::size_t i = 0;
#if defined(QUATKIT_DETAIL_INTERLEAVED3)
  // The same, for a register of vectors at a time (detail/interleaved3.hpp).
  // Not floats in WebAssembly, where clang's own loop measured faster.
#if defined(__wasm__)
  constexpr bool in_registers = std::is_same_v<T, double>;
#else
  constexpr bool in_registers = std::is_same_v<T, float> || std::is_same_v<T, double>;
#endif
  if constexpr (in_registers) {
    constexpr std::size_t w = detail::interleaved3_width<T>;
    const auto block = [=](std::size_t j) noexcept {
      detail::lanes3<T> x, y, z;
      detail::deinterleave3(vectors_in + 3 * j, x, y, z);
      const detail::lanes3<T> cx = u.y * z - u.z * y, cy = u.z * x - u.x * z, cz = u.x * y - u.y * x;
      const detail::lanes3<T> tx = cx + cx, ty = cy + cy, tz = cz + cz;
      const detail::lanes3<T> ox = x + qw * tx + (u.y * tz - u.z * ty), oy = y + qw * ty + (u.z * tx - u.x * tz),
                              oz = z + qw * tz + (u.x * ty - u.y * tx);
      detail::interleave3(ox, oy, oz, vectors_out + 3 * j);
    };
    // Three lines of each array (64 / sizeof(T) vectors, whole blocks) per
    // step, asked for 2 KiB ahead (detail/prefetch.hpp; not in wasm).
    constexpr std::size_t step = 64 / sizeof(T), ahead = detail::prefetch_bytes_ahead / (3 * sizeof(T));
    static_assert(step % w == 0, "a step is whole blocks");
    using detail::prefetch_for, detail::stream_of;
    i = detail::prefetching_steps<step, ahead>(
        n,
        [=](std::size_t j) noexcept {
          for (std::size_t k = 0; k < step; k += w) block(j + k);
        },
        stream_of<prefetch_for::read>(vectors_in, 3), stream_of<prefetch_for::write>(vectors_out, 3));
    for (const std::size_t blocks_end = n - n % w; i < blocks_end; i += w) block(i);
  }
#endif
  for (; i < n; ++i) {
    const vec3<T> v = detail::load_vec3(vectors_in + 3 * i);
    const vec3<T> c = cross(u, v), t = c + c;
    detail::store_vec3(vectors_out + 3 * i, v + qw * t + cross(u, t));
  }
}

/// Rotates vector i by quaternion i: vectors_out[i] = rotate(quats[i], vectors_in[i])
/// (fast form, as above; bit-identical to `rotate`).  Assumes unit quaternions.
/// quats: 4n scalars in `order`; vectors: 3n scalars each.  vectors_out ==
/// vectors_in is allowed; vectors_out must not overlap quats.
template <class T>
void rotate_vectors(const T* quats, const T* vectors_in, T* vectors_out, std::size_t n, component_order order) noexcept {
  detail::rotate_each(quats, vectors_in, vectors_out, n, order,
                      [](const quaternion<T>& q, const vec3<T>& v) noexcept { return quatkit::rotate(q, v); });
}

/// The Hamilton products out[i] = a[i] * b[i] (as rotations: b[i] first, then
/// a[i]).  Bit-identical to `operator*`.  No unit assumption (the product of
/// any quaternions).  4n scalars each, all in `order`; out may be a, b or
/// both (a == b == out squares in place).
/// @code
/// const double a[8] = {0, 1, 0, 0, 0, 0, 1, 0};  // i, j (wxyz)
/// const double b[8] = {0, 0, 1, 0, 0, 0, 0, 1};  // j, k
/// double out[8];
/// multiply_pairs(a, b, out, 2, component_order::wxyz);  // i·j = k, j·k = i
/// for (double v : out) std::cout << v << ' ';
/// std::cout << '\n';
/// // → 0 0 0 1 0 1 0 0
/// @endcode
template <class T>
void multiply_pairs(const T* a, const T* b, T* out, std::size_t n, component_order order) noexcept {
  detail::with_layout(order, [n, a, b, out](auto lay) noexcept {
    // (Captures listed in the order the old loop first used them: the closure's
    // layout, and so the WebAssembly object, stay as they were.)
    using L = decltype(lay);
#if defined(QUATKIT_DETAIL_QUATERNION_REGISTER)
    // Doubles: one product per register, 3 permutes instead of GCC's 9 (see
    // there); floats are faster left to the vectorizer (measured, bench/notes.md).
    // Two records (one 64-byte line of each array) per step, each line asked
    // for 2 KiB ahead (detail/prefetch.hpp; not in wasm); the last records without.
    if constexpr (sizeof(T) == 8) {
      const auto product = [=](std::size_t i) noexcept {
        detail::register4<T> qb, q;
        detail::load_register4(b + 4 * i, qb);
        detail::hamilton_product<L>(a + 4 * i, qb, q);
        detail::store_register4(out + 4 * i, q);
      };
      using detail::prefetch_for, detail::stream_of;
      std::size_t i = detail::prefetching_steps<2>(
          n,
          [=](std::size_t j) noexcept {
            product(j);
            product(j + 1);
          },
          stream_of<prefetch_for::read>(a, 4), stream_of<prefetch_for::read>(b, 4), stream_of<prefetch_for::write>(out, 4));
      for (; i < n; ++i) product(i);
      return;
    }
#endif
    const auto product = [=](std::size_t i) noexcept {
      const quaternion<T> qa = L::load(a + 4 * i);
      const quaternion<T> qb = L::load(b + 4 * i);
      L::store(out + 4 * i, qa * qb);
    };
    // Floats: sixteen records (four lines of each array) per step, asked for
    // ahead (detail/prefetch.hpp; not in wasm); a step of sixteen keeps the
    // vectorizer's loop (a step of four: 1.8-2.7 of GLM at N = 1,000, not 0.7-0.8).
    std::size_t i = 0;
    if constexpr (std::is_same_v<T, float> && detail::prefetch_available) {
      using detail::prefetch_for, detail::stream_of;
      i = detail::prefetching_steps<16>(
          n,
          [=](std::size_t j) noexcept {
            for (std::size_t k = 0; k < 16; ++k) product(j + k);
          },
          stream_of<prefetch_for::read>(a, 4), stream_of<prefetch_for::read>(b, 4), stream_of<prefetch_for::write>(out, 4));
    }
    for (; i < n; ++i) product(i);
  });
}

/// out[i] = normalized(in[i]) = in[i] / ‖in[i]‖, bit-identical to
/// `normalized`, including its handling of tiny and huge components and its
/// fallback: the zero quaternion becomes the identity (in the array's order,
/// so [0, 0, 0, 1] for xyzw).  A NaN/inf component gives a non-finite
/// result, as in `normalized`.  No unit assumption.  4n scalars each, in `order`; out == in is allowed.
/// @code
/// const float in[8] = {0, 0, 3, 4, 0, 0, 0, 0};  // xyzw; the second is zero
/// float out[8];
/// normalize(in, out, 2, component_order::xyzw);
/// for (float v : out) std::cout << v << ' ';
/// std::cout << '\n';
/// // → 0 0 0.6 0.8 0 0 0 1
/// @endcode
template <class T>
void normalize(const T* in, T* out, std::size_t n, component_order order) noexcept {
  detail::with_layout(order, [=](auto lay) noexcept {
    using L = decltype(lay);
    std::size_t i = 0;
#if defined(QUATKIT_DETAIL_LANE_SQRT) && defined(QUATKIT_DETAIL_QUATERNION_REGISTER)
    // `normalized`'s common path (a sum of squares in the normal range), for
    // a block of lanes at once: its roots and divisions in one vector
    // instruction each instead of one per element; a block with any other
    // element takes `normalized` element by element.
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
      constexpr std::size_t w = detail::lane_count<T>;
      for (const std::size_t blocks_end = n - n % w; i < blocks_end; i += w) {
        detail::lanes<T> s2;
        for (std::size_t j = 0; j < w; ++j) s2[j] = squared_norm(L::load(in + 4 * (i + j)));
        bool common = true;
        for (std::size_t j = 0; j < w; ++j) common &= s2[j] >= std::numeric_limits<T>::min() && s2[j] <= std::numeric_limits<T>::max();
        if (!common) {
          for (std::size_t j = 0; j < w; ++j) L::store(out + 4 * (i + j), quatkit::normalized(L::load(in + 4 * (i + j))));
          continue;
        }
        detail::lanes<T> root;
        detail::lane_sqrt(s2, root);
        const detail::lanes<T> k = T(1) / root;
        for (std::size_t j = 0; j < w; ++j) {  // q * k: k times each component, in memory order
          detail::register4<T> q;
          detail::load_register4(in + 4 * (i + j), q);
          detail::store_register4(out + 4 * (i + j), q * k[j]);
        }
      }
    }
#endif
    for (; i < n; ++i) L::store(out + 4 * i, quatkit::normalized(L::load(in + 4 * i)));
  });
}

/// out[i] ≈ slerp(a[i], b[i], t, arc::shortest) (slerp.hpp; Shoemake 1985,
/// with Kahan's atan2 angle): the shortest arc (b[i] or −b[i], whichever has
/// dot(a[i], ·) ≥ 0, so the rotation swept is at most 180°), at constant
/// angular speed; identical, nearly identical and opposite (b = −a) pairs are
/// all handled.  No unit assumption: like `slerp`, the inputs are normalized
/// first and the results are unit quaternions.  4n scalars each, all in
/// `order`; out may be a or b.
///
/// Not bit-identical with the scalar `slerp`: for t ∈ [0, 1] the body is a
/// vectorizable polynomial evaluation with no libm call
/// (detail/slerp_block.hpp), several times faster.  Accuracy there, against a
/// long-double reference over seeded random unit pairs and the edge cases
/// (θ from 1e-1 to 1e-15 and 0, identical, opposite, dot(a, b) = 0 and near
/// it; tests/core/test_batch.cpp): max |component error| 1.5 ulp of 1
/// measured (1.7e-7 float, 3.4e-16 double), asserted ≤ 4 ulp (4.8e-7,
/// 8.9e-16); within 8 ulp of the scalar `slerp` (2.3 measured); unit to
/// ~1 ulp.  Where dot(a[i], b[i]) is within rounding of 0 (both arcs are 180°
/// rotations) the sign test may pick the other arc than `slerp` does.  t = 0
/// gives normalized(a[i]) and t = 1 the chosen end, bitwise, as in `slerp`.
/// Every other element — t outside [0, 1] (extrapolation) or NaN, an input
/// that is zero (taken as the identity), tiny, huge, NaN or infinite — gets
/// exactly the scalar `slerp` result.
/// @code
/// const quatf b = from_axis_angle(vec3f{0, 0, 1}, radians_from_degrees(90.0f));
/// const float a4[4] = {1, 0, 0, 0}, b4[4] = {b.w, b.x, b.y, b.z};
/// float out[4];
/// slerp_pairs(a4, b4, 0.5f, out, 1, component_order::wxyz);
/// std::cout << out[0] << ' ' << out[3] << '\n';
/// // → 0.92388 0.382683
/// @endcode
template <class T>
void slerp_pairs(const T* a, const T* b, typename quaternion<T>::value_type t, T* out, std::size_t n,
                 component_order order) noexcept {
  detail::with_layout(order, [=](auto lay) noexcept {
    using L = decltype(lay);
    if constexpr (detail::slerp_block_supported<T>) {
      detail::slerp_blocks<L>(a, b, &t, 0, out, n);
    } else {
      for (std::size_t i = 0; i < n; ++i)
        L::store(out + 4 * i, quatkit::slerp(L::load(a + 4 * i), L::load(b + 4 * i), t, arc::shortest));
    }
  });
}

/// out[i] ≈ slerp(a[i], b[i], t[i], arc::shortest): as above (same accuracy,
/// same bitwise endpoints and scalar fallback) with one parameter per pair
/// (t: n scalars).  out may be a or b; t must not overlap out.
template <class T>
void slerp_pairs(const T* a, const T* b, const T* t, T* out, std::size_t n, component_order order) noexcept {
  detail::with_layout(order, [=](auto lay) noexcept {
    using L = decltype(lay);
    if constexpr (detail::slerp_block_supported<T>) {
      detail::slerp_blocks<L>(a, b, t, 1, out, n);
    } else {
      for (std::size_t i = 0; i < n; ++i)
        L::store(out + 4 * i, quatkit::slerp(L::load(a + 4 * i), L::load(b + 4 * i), t[i], arc::shortest));
    }
  });
}

/// The sheet's matrix M_q of each quaternion, bit-identical to `to_mat3(q)`:
/// mats_out[9i .. 9i + 9) is M_{quats[i]} in column-major order (m[3] is
/// row 0, column 1), ready for `uniformMatrix3fv` or gl-matrix's mat3.
/// Assumes unit quaternions (for ‖q‖ ≠ 1, M_q is not a rotation; sheet,
/// note 8).  mats_out must not overlap quats.
template <class T>
void to_mat3(const T* quats, T* mats_out, std::size_t n, component_order order) noexcept {
  detail::with_layout(order, [=](auto lay) noexcept {
    using L = decltype(lay);
#if defined(QUATKIT_DETAIL_QUATERNION_REGISTER)
    // Not doubles in WebAssembly: eight of them are four 128-bit registers
    // there, and the register form measured no faster than the loop.
#if defined(__wasm__)
    constexpr bool in_register = std::is_same_v<T, float>;
#else
    constexpr bool in_register = std::is_same_v<T, float> || std::is_same_v<T, double>;
#endif
    if constexpr (in_register) {
      // Each record's lines asked for ahead (detail/prefetch.hpp; not in wasm).
      const auto matrix = [=](std::size_t j) noexcept { detail::rotation_matrix<L>(quats + 4 * j, mats_out + 9 * j); };
      using detail::prefetch_for, detail::stream_of;
      std::size_t i = detail::prefetching_steps<1>(n, matrix, stream_of<prefetch_for::read>(quats, 4),
                                                   stream_of<prefetch_for::write>(mats_out, 9));
      for (; i < n; ++i) matrix(i);
      return;
    }
#endif
    for (std::size_t i = 0; i < n; ++i) {
      const mat3<T> m = quatkit::to_mat3(L::load(quats + 4 * i));
      for (std::size_t k = 0; k < 9; ++k) mats_out[9 * i + k] = m.m[k];
    }
  });
}

/// The 4×4 homogeneous form of M_q (no translation: last row and column
/// (0, 0, 0, 1)), column-major, bit-identical to `to_mat4(q)`; what gl-matrix's
/// `mat4.fromQuat` and three.js's `makeRotationFromQuaternion` produce.
/// Assumes unit quaternions.  mats_out: 16n scalars, must not overlap quats.
template <class T>
void to_mat4(const T* quats, T* mats_out, std::size_t n, component_order order) noexcept {
  detail::with_layout(order, [=](auto lay) noexcept {
    using L = decltype(lay);
    for (std::size_t i = 0; i < n; ++i) {
      const mat4<T> m = quatkit::to_mat4(L::load(quats + 4 * i));
      for (std::size_t k = 0; k < 16; ++k) mats_out[16 * i + k] = m.m[k];
    }
  });
}

}  // namespace quatkit
