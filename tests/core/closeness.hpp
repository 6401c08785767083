// How far a computed value is from its reference, for the property tests'
// worst-error measurements and CHECKs.  Every distance here propagates NaN
// (a NaN component makes the distance NaN, so `distance <= tol` fails):
// std::fmax would silently drop it.
#pragma once

#include <cmath>
#include <cstddef>
#include <type_traits>

#include <quatkit/algebra.hpp>
#include <quatkit/matrix.hpp>
#include <quatkit/quaternion.hpp>

#include "reference.hpp"

namespace quatkit_test {

/// "float" or "double", for the `accuracy <area> <what> <type>` lines.
template <class T> const char* type_name() { return std::is_same<T, float>::value ? "float" : "double"; }

/// Whether batch kernels can be held to the scalar functions' bits: the
/// suites are built with -ffp-contract=off, but GCC's vectorizer forms fused
/// multiply-adds anyway on FMA targets (GCC 12, -O2 -mfma; see
/// test_batch.cpp), and such a build is held to a few ulp instead.
#if defined(__GNUC__) && !defined(__clang__) && defined(__OPTIMIZE__) && (defined(__FP_FAST_FMA) || defined(__FP_FAST_FMAF))
inline constexpr bool batch_bit_exact = false;
#else
inline constexpr bool batch_bit_exact = true;
#endif

/// worst = max(worst, d), keeping a NaN once seen.
template <class T> void keep_worst(T& worst, T d) {
  if (d > worst || d != d) worst = d;
}

/// True when a component is NaN.
template <class T> bool has_nan(const quatkit::quaternion<T>& q) {
  return std::isnan(q.w) || std::isnan(q.x) || std::isnan(q.y) || std::isnan(q.z);
}

/// max |aᵢ − bᵢ| over the four components, in long double.
template <class A, class B> LD max_abs_diff(const quatkit::quaternion<A>& a, const quatkit::quaternion<B>& b) {
  LD e = 0;
  keep_worst(e, std::fabs(static_cast<LD>(a.w) - static_cast<LD>(b.w)));
  keep_worst(e, std::fabs(static_cast<LD>(a.x) - static_cast<LD>(b.x)));
  keep_worst(e, std::fabs(static_cast<LD>(a.y) - static_cast<LD>(b.y)));
  keep_worst(e, std::fabs(static_cast<LD>(a.z) - static_cast<LD>(b.z)));
  return e;
}

/// max |aᵢ − bᵢ| up to the sign of b (q and −q are the same rotation):
/// small exactly when a and b are close as rotations.
template <class A, class B> LD sign_free_distance(const quatkit::quaternion<A>& a, const quatkit::quaternion<B>& b) {
  const LD plus = max_abs_diff(a, b), minus = max_abs_diff(a, -b);
  return plus != plus || minus != minus ? plus + minus : std::fmin(plus, minus);
}

/// max |aᵢⱼ − bᵢⱼ| over the nine entries, in T.
template <class T> T max_abs_diff(const quatkit::mat3<T>& a, const quatkit::mat3<T>& b) {
  T e = 0;
  for (std::size_t i = 0; i < 9; ++i) keep_worst(e, std::fabs(a.m[i] - b.m[i]));
  return e;
}
/// max |aᵢⱼ − bᵢⱼ| over the nine entries, in long double.
inline LD max_abs_diff(const mat3_ld& a, const mat3_ld& b) {
  LD e = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) keep_worst(e, std::fabs(a.a[i][j] - b.a[i][j]));
  return e;
}

}  // namespace quatkit_test
