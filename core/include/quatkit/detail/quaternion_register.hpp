// quatkit/detail/quaternion_register.hpp — one quaternion held in one SIMD
// register (GCC/Clang vector extensions: 4 floats = 16 bytes, 4 doubles = 32
// bytes, whatever the target; the compiler lowers them to the widest vectors
// it has, two halves on plain SSE2), in the memory order of a batch array.
//
// Why: GCC vectorizes the batch loops of interleaved quaternions by shuffling
// every component into place (9 permutes per Hamilton product of doubles at
// -O3 -march=native), where the product needs only 3 permutes of b if each
// component of a is broadcast and multiplied by a permuted, sign-flipped b.
// The operations per component are the scalar function's, in its order (a
// sign flip is exact and t + (−p) ≡ t − p), so the results are bit-identical.
#pragma once

#if (defined(__GNUC__) || defined(__clang__)) && !defined(QUATKIT_NO_VECTOR_EXTENSIONS)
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
#if defined(__clang__)
  const register4<T> p = __builtin_shufflevector(v, v, i0, i1, i2, i3);
#else
  const register4<T> p = __builtin_shuffle(v, bits{i0, i1, i2, i3});
#endif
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

}  // namespace quatkit::detail

#endif
