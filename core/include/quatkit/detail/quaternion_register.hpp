// quatkit/detail/quaternion_register.hpp — one quaternion held in one SIMD
// register (GCC/Clang vector extensions: 4 floats = 16 bytes, 4 doubles = 32
// bytes, whatever the target; the compiler lowers them to the widest vectors
// it has, two halves on plain SSE2), in the memory order of a batch array.
//
// Clang, and GCC from 12 (__builtin_shufflevector); elsewhere
// QUATKIT_DETAIL_QUATERNION_REGISTER is undefined and the kernels keep their
// plain loops.
//
// Why: GCC vectorizes the batch loops of interleaved quaternions by shuffling
// every component into place (9 permutes per Hamilton product of doubles at
// -O3 -march=native), where the product needs only 3 permutes of b if each
// component of a is broadcast and multiplied by a permuted, sign-flipped b.
// The operations per component are the scalar function's, in its order (a
// sign flip is exact and t + (−p) ≡ t − p), so the results are bit-identical.
#pragma once

#if (defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 12)) && !defined(QUATKIT_NO_VECTOR_EXTENSIONS)
#define QUATKIT_DETAIL_QUATERNION_REGISTER 1

#include <cstdint>
#include <cstring>

namespace quatkit::detail {

template <class T> struct register4_of;
template <> struct register4_of<float> {
  typedef float type __attribute__((vector_size(16)));
  typedef std::int32_t bits __attribute__((vector_size(16)));
  static constexpr std::int32_t sign = INT32_MIN;
};
template <> struct register4_of<double> {
  typedef double type __attribute__((vector_size(32)));
  typedef std::int64_t bits __attribute__((vector_size(32)));
  static constexpr std::int64_t sign = INT64_MIN;
};

/// Four scalars in memory order; `bits` the same register as integers.
template <class T> using register4 = typename register4_of<T>::type;

// Registers pass by reference, never by value: a 32-byte vector argument or
// result would have a different ABI in a translation unit built without AVX
// (GCC's -Wpsabi), and these inline functions may be instantiated in both.
template <class T> inline void load_register4(const T* p, register4<T>& v) noexcept { std::memcpy(&v, p, sizeof v); }
template <class T> inline void store_register4(T* p, const register4<T>& v) noexcept { std::memcpy(p, &v, sizeof v); }

/// (v[i0], v[i1], v[i2], v[i3]) with lane k negated where bit k of `negate` is set.
template <int i0, int i1, int i2, int i3, unsigned negate, class T>
inline void permute_negate(const register4<T>& v, register4<T>& out) noexcept {
  using bits = typename register4_of<T>::bits;
  constexpr auto s = register4_of<T>::sign;
  const register4<T> p = __builtin_shufflevector(v, v, i0, i1, i2, i3);
  constexpr bits mask{negate & 1 ? s : 0, negate & 2 ? s : 0, negate & 4 ? s : 0, negate & 8 ? s : 0};
  out = reinterpret_cast<register4<T>>(reinterpret_cast<bits>(p) ^ mask);
}

/// The Hamilton product of a and b, both in layout L (detail::layout): for
/// each component, a.w·b₁ + a.x·b₂ + a.y·b₃ + a.z·b₄ with the signs and
/// factors of `operator*` (algebra.hpp), summed left to right as it does.
template <class L, class T> inline void hamilton_product(const T* a, const register4<T>& b, register4<T>& out) noexcept {
  // Slot of component c (0 w, 1 x, 2 y, 3 z) in memory, and component at slot k.
  constexpr auto slot = [](int c) { return static_cast<int>(c == 0 ? L::iw : c == 1 ? L::ix : c == 2 ? L::iy : L::iz); };
  constexpr auto at = [](int k) {
    return k == static_cast<int>(L::iw) ? 0 : k == static_cast<int>(L::ix) ? 1 : k == static_cast<int>(L::iy) ? 2 : 3;
  };
  // The term of a's component ca in output component c: b's component
  // (ca xor c: the table of i, j, k) and whether it is subtracted.
  constexpr auto factor = [](int ca, int c) { return ca ^ c; };
  constexpr auto minus = [](int ca, int c) {
    return ca != 0 && (c == 0 || (ca == 1 && c == 2) || (ca == 2 && c == 3) || (ca == 3 && c == 1));
  };
  constexpr auto index = [=](int ca, int k) { return slot(factor(ca, at(k))); };
  constexpr auto mask = [=](int ca) {
    return unsigned(minus(ca, at(0))) | unsigned(minus(ca, at(1))) << 1 | unsigned(minus(ca, at(2))) << 2 |
           unsigned(minus(ca, at(3))) << 3;
  };
  register4<T> t1, t2, t3;
  permute_negate<index(1, 0), index(1, 1), index(1, 2), index(1, 3), mask(1), T>(b, t1);
  permute_negate<index(2, 0), index(2, 1), index(2, 2), index(2, 3), mask(2), T>(b, t2);
  permute_negate<index(3, 0), index(3, 1), index(3, 2), index(3, 3), mask(3), T>(b, t3);
  out = a[L::iw] * b + a[L::ix] * t1 + a[L::iy] * t2 + a[L::iz] * t3;
}

template <class T> struct register8_of;
template <> struct register8_of<float> {
  typedef float type __attribute__((vector_size(32)));
  typedef std::int32_t bits __attribute__((vector_size(32)));
};
template <> struct register8_of<double> {
  typedef double type __attribute__((vector_size(64)));
  typedef std::int64_t bits __attribute__((vector_size(64)));
};
/// Eight scalars: the first eight entries of a column-major 3×3 matrix.
template <class T> using register8 = typename register8_of<T>::type;

/// M_q of the quaternion at q (layout L) into m[0 .. 9), column-major,
/// bit-identical to `to_mat3` (to_matrix.hpp): every entry is 2 (p ± p') or
/// 1 − 2 (p + p') for two products p, p' of components, so m[0 .. 8) is
/// two products of permuted copies of q, a sign flip (exact), a sum, a
/// doubling and, on the diagonal, 1 − that: the scalar function's operations
/// in its order, for eight entries at once; m[8] is scalar.
template <class L, class T> inline void rotation_matrix(const T* q, T* m) noexcept {
  using bits = typename register8_of<T>::bits;
  constexpr auto s = register4_of<T>::sign;
  constexpr int w = L::iw, x = L::ix, y = L::iy, z = L::iz;
  register4<T> qq;
  load_register4(q, qq);
  // Entries m00 m10 m20 m01 m11 m21 m02 m12: p = a·b, p' = c·d, and the sign of p'.
  //   m00 = 1 − 2 (yy + zz)   m10 = 2 (xy + sz)   m20 = 2 (xz − sy)   m01 = 2 (xy − sz)
  //   m11 = 1 − 2 (xx + zz)   m21 = 2 (yz + sx)   m02 = 2 (xz + sy)   m12 = 2 (yz − sx)
  const register8<T> a = __builtin_shufflevector(qq, qq, y, x, x, x, x, y, x, y);
  const register8<T> b = __builtin_shufflevector(qq, qq, y, y, z, y, x, z, z, z);
  const register8<T> c = __builtin_shufflevector(qq, qq, z, w, w, w, z, w, w, w);
  const register8<T> d = __builtin_shufflevector(qq, qq, z, z, y, z, z, x, y, x);
  constexpr bits minus{0, 0, s, s, 0, 0, 0, s};
  const register8<T> p = a * b, p2 = reinterpret_cast<register8<T>>(reinterpret_cast<bits>(c * d) ^ minus);
  const register8<T> doubled = 2 * (p + p2);
  const register8<T> diagonal = 1 - doubled;
  // The diagonal lanes (0 and 4) take 1 − 2 (p + p'): a select, so that a
  // zero entry keeps its sign (0 + (−0) would not).
  const bits on_diagonal{-1, 0, 0, 0, -1, 0, 0, 0};
  const register8<T> entries =
      reinterpret_cast<register8<T>>((reinterpret_cast<bits>(diagonal) & on_diagonal) | (reinterpret_cast<bits>(doubled) & ~on_diagonal));
  std::memcpy(m, &entries, sizeof entries);
  const T qx = q[x], qy = q[y];
  m[8] = 1 - 2 * (qx * qx + qy * qy);
}

}  // namespace quatkit::detail

#endif
