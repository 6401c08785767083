// quatkit/algebra.hpp — the reference sheet's section 3: addition, Hamilton
// product, scaling, dot product, norm, identity, conjugate, inverse and
// normalization; plus the comparisons of section 4 (q and −q are the same
// rotation) and a canonical form.
#pragma once

#include <cmath>
#include <limits>

#include "quaternion.hpp"
#include "result.hpp"

namespace quatkit {

template <class T> constexpr quaternion<T> operator+(const quaternion<T>& a, const quaternion<T>& b) noexcept {
  return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T> constexpr quaternion<T> operator-(const quaternion<T>& a, const quaternion<T>& b) noexcept {
  return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
}
/// −q: the same rotation as q (sheet, section 4), a different quaternion.
template <class T> constexpr quaternion<T> operator-(const quaternion<T>& q) noexcept { return {-q.w, -q.x, -q.y, -q.z}; }
/// (k)[s, v] = [ks, kv].  Scalars are never deduced (`typename quaternion<T>::value_type`):
/// `2.0 * quatf{...}` is a quatf (the double converted to float), as with `slerp`'s `t`.
template <class T> constexpr quaternion<T> operator*(typename quaternion<T>::value_type k, const quaternion<T>& q) noexcept { return {k * q.w, k * q.x, k * q.y, k * q.z}; }
template <class T> constexpr quaternion<T> operator*(const quaternion<T>& q, typename quaternion<T>::value_type k) noexcept { return k * q; }
/// q / k = [s/k, v/k]; k = 0 gives IEEE infinities (a division you asked for).
template <class T> constexpr quaternion<T> operator/(const quaternion<T>& q, typename quaternion<T>::value_type k) noexcept { return {q.w / k, q.x / k, q.y / k, q.z / k}; }

/// The Hamilton product [s₁, v₁][s₂, v₂] = [s₁s₂ − v₁·v₂, s₁v₂ + s₂v₁ + v₁×v₂].
/// Not commutative.  As rotations, a * b applies b first, then a:
/// Rot_a(Rot_b(v)) = Rot_{ab}(v).
template <class T> constexpr quaternion<T> operator*(const quaternion<T>& a, const quaternion<T>& b) noexcept {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
/// In-place a = a + b (and a − b, a·b, a·k, a / k below).
/// @code
/// quatd q{1, 0, 0, 0};
/// q += quatd{0, 1, 0, 0};
/// q *= 2.0;
/// std::cout << q << '\n';
/// // → [2, (2, 0, 0)]
/// @endcode
template <class T> constexpr quaternion<T>& operator+=(quaternion<T>& a, const quaternion<T>& b) noexcept { return a = a + b; }
/// In-place a = a − b.
/// @code
/// quatd q{1, 1, 0, 0};
/// q -= quatd{0, 1, 0, 0};
/// std::cout << q << '\n';
/// // → [1, (0, 0, 0)]
/// @endcode
template <class T> constexpr quaternion<T>& operator-=(quaternion<T>& a, const quaternion<T>& b) noexcept { return a = a - b; }
/// In-place a = a · b (b applied first as rotations), or a = a · k.
/// @code
/// quatd q = from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(30.0));
/// q *= from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(60.0));
/// std::cout << degrees_from_radians(angle(q)) << '\n';
/// // → 90
/// @endcode
template <class T> constexpr quaternion<T>& operator*=(quaternion<T>& a, const quaternion<T>& b) noexcept { return a = a * b; }
template <class T> constexpr quaternion<T>& operator*=(quaternion<T>& a, typename quaternion<T>::value_type k) noexcept { return a = a * k; }
/// In-place a = a / k.
/// @code
/// quatd q{2, 0, 0, 2};
/// q /= 2.0;
/// std::cout << q << '\n';
/// // → [1, (0, 0, 1)]
/// @endcode
template <class T> constexpr quaternion<T>& operator/=(quaternion<T>& a, typename quaternion<T>::value_type k) noexcept { return a = a / k; }

/// Composition of rotations, named: `compose(second, first)` = second * first,
/// the rotation that applies `first`, then `second`.
/// @code
/// // a quarter turn about z first, then a half turn about x
/// const quatd first = from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0));
/// const quatd second = from_axis_angle(vec3d{1, 0, 0}, radians_from_degrees(180.0));
/// std::cout << format(compose(second, first), notation::array_wxyz, 6) << '\n';
/// // → [4.32978e-17, 0.707107, -0.707107, 4.32978e-17]
/// @endcode
template <class T> constexpr quaternion<T> compose(const quaternion<T>& second, const quaternion<T>& first) noexcept {
  return second * first;
}

/// [s₁, v₁]·[s₂, v₂] = s₁s₂ + v₁·v₂ (the 4-D dot product).
template <class T> constexpr T dot(const quaternion<T>& a, const quaternion<T>& b) noexcept {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}
/// ‖q‖² = s² + x² + y² + z² (the *squared* norm; Boost.Math and numpy-quaternion call this `norm`).
template <class T> constexpr T squared_norm(const quaternion<T>& q) noexcept { return dot(q, q); }

/// ‖q‖ = √(s² + x² + y² + z²), correct over the whole finite range: no
/// overflow for components near the largest finite value, no underflow for
/// tiny ones.
template <class T> T norm(const quaternion<T>& q) noexcept {
  const T s2 = squared_norm(q);
  if (std::isnormal(s2)) return std::sqrt(s2);
  // Zero, subnormal or overflowing sum of squares: rescale by the largest magnitude.
  if (!is_finite(q)) return std::sqrt(s2);  // NaN stays NaN; ±inf gives inf
  const T m = std::fmax(std::fmax(std::fabs(q.w), std::fabs(q.x)), std::fmax(std::fabs(q.y), std::fabs(q.z)));
  if (m == 0) return 0;
  const quaternion<T> u = q / m;
  return m * std::sqrt(squared_norm(u));
}

/// The conjugate [s, −v]; for a unit quaternion, also its inverse.
/// @code
/// std::cout << conjugate(quatd{1, 2, 3, 4}) << '\n';
/// // → [1, (-2, -3, -4)]
/// @endcode
template <class T> constexpr quaternion<T> conjugate(const quaternion<T>& q) noexcept { return {q.w, -q.x, -q.y, -q.z}; }

namespace detail {
// The rare paths of the rescaling functions below are kept out of line, so
// that the common path stays small enough to inline into callers and loops
// (measured: decompose_swing_twist 29 -> 7 ns with it, as before the rescaling).
#if defined(__GNUC__) || defined(__clang__)
#define QUATKIT_DETAIL_RARE __attribute__((noinline))
#elif defined(_MSC_VER)
#define QUATKIT_DETAIL_RARE __declspec(noinline)
#else
#define QUATKIT_DETAIL_RARE
#endif

// True when a sum of squares s2 lies well inside the normal range: then the
// products of two components are normal or negligible (below ε² s2), and 1/s2
// and 2/s2 are normal too.  The common-path test of every function that
// promises "any non-zero q": outside it (tiny, huge, zero or non-finite q)
// they rescale q by a power of two first.  False for NaN.
template <class T> constexpr bool square_sum_in_range(T s2) noexcept {
  return s2 >= T(4) * std::numeric_limits<T>::min() && s2 <= T(0.25) / std::numeric_limits<T>::min();
}

// The exponent e with 2^−e q's largest |component| in [1, 2), for finite
// non-zero q.  Scaling by 2^−e is exact (up to the bits of components 2^p
// below the largest that it takes under the normals, which are negligible).
template <class T> int binade_exponent(const quaternion<T>& q) noexcept {
  return std::ilogb(std::fmax(std::fmax(std::fabs(q.w), std::fabs(q.x)), std::fmax(std::fabs(q.y), std::fabs(q.z))));
}
// 2^k q, exactly (rounded once where a component leaves the finite or normal range).
template <class T> quaternion<T> times_pow2(const quaternion<T>& q, int k) noexcept {
  return {std::ldexp(q.w, k), std::ldexp(q.x, k), std::ldexp(q.y, k), std::ldexp(q.z, k)};
}

// q / max|qᵢ| (q unchanged when it is zero): brings the sum of squares into
// the normal range, so a denormal or huge q normalizes to full precision.
template <class T> quaternion<T> rescaled(const quaternion<T>& q) noexcept {
  const T m = std::fmax(std::fmax(std::fabs(q.w), std::fabs(q.x)), std::fmax(std::fabs(q.y), std::fabs(q.z)));
  return m > 0 ? q / m : q;
}

// `normalized` off its common path (a sum of squares that is zero, subnormal,
// infinite or NaN).  Out of line under Clang, which otherwise declined to
// inline `normalized` into the batch loops at all (in wasm the call per
// element cost 5× the arithmetic: normalizeArray 21 -> 4.2 ns per element);
// GCC inlines the whole function, and is faster left to do so.
template <class T>
#if defined(__clang__)
__attribute__((noinline))
#endif
quaternion<T> normalized_rare(const quaternion<T>& q, T s2) noexcept {
  if (!is_finite(q)) return q * s2;  // NaN/inf propagate as NaN
  const quaternion<T> u = rescaled(q);
  const T u2 = squared_norm(u);
  if (u2 == 0) return quaternion<T>::identity();
  return u * (T(1) / std::sqrt(u2));
}
}  // namespace detail

/// q / ‖q‖, checked: errc::zero_norm for the zero quaternion (and for one so
/// tiny that it is zero in every component), errc::non_finite for NaN/inf.
/// Where `normalized` succeeds the two agree bit for bit: the common case (a
/// sum of squares in the normal range) is the same one multiply, and only a
/// tiny, huge or non-finite q takes the slower checked path.
/// @code
/// std::cout << try_normalized(quatd{0, 3, 0, 4}).value() << '\n';
/// std::cout << to_string(try_normalized(quatd::zero()).error().code) << '\n';
/// // → [0, (0.6000000000000001, 0, 0.8)]
/// // → zero_norm
/// @endcode
template <class T> result<quaternion<T>> try_normalized(const quaternion<T>& q) noexcept {
  const T s2 = squared_norm(q);
  if (std::isnormal(s2)) return q * (T(1) / std::sqrt(s2));
  if (!is_finite(q)) return error{errc::non_finite, "normalized: q has a NaN or infinite component"};
  const quaternion<T> u = detail::rescaled(q);
  const T u2 = squared_norm(u);
  if (u2 == 0) return error{errc::zero_norm, "normalized: q is the zero quaternion"};
  return u * (T(1) / std::sqrt(u2));
}

/// q / ‖q‖ (sheet: "Normalisation").  Precondition: q ≠ 0.  Fallback: the zero
/// quaternion normalizes to the identity (finite, documented; use
/// `try_normalized` to detect it).  NaN/inf components propagate.
template <class T> quaternion<T> normalized(const quaternion<T>& q) noexcept {
  const T s2 = squared_norm(q);
  if (std::isnormal(s2)) return q * (T(1) / std::sqrt(s2));
  return detail::normalized_rare(q, s2);
}

namespace detail {
// `inverse` off its common path: zero (the fallback, zero), non-finite
// (propagates), or a sum of squares out of range, where q⁻¹ = 2^−e (2^−e q)⁻¹
// is computed at the scale 2^−e q and rescaled once.  That last step is the
// only rounding past the common path's: ±inf exactly where a component of
// the true inverse exceeds the largest finite value (‖q‖ below ~1/max),
// subnormal where it is that small (‖q‖ near max).  Found by
// tests/core/test_magnitudes.cpp: 1/‖q‖² overflowed to a zero inverse.
template <class T> QUATKIT_DETAIL_RARE quaternion<T> inverse_rare(const quaternion<T>& q, T s2) noexcept {
  if (!is_finite(q)) return conjugate(q) * (T(1) / s2);
  if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) return quaternion<T>::zero();
  const int e = binade_exponent(q);
  const quaternion<T> u = times_pow2(q, -e);
  return times_pow2(conjugate(u) * (T(1) / squared_norm(u)), -e);
}
}  // namespace detail

/// q⁻¹, checked: errc::zero_norm for q = 0, errc::non_finite for a NaN/inf
/// component or when q⁻¹ overflows (‖q‖ below ~1/max, only for q of
/// subnormal size).  Where it succeeds it equals `inverse` bit for bit (the same
/// two paths).
/// @code
/// std::cout << try_inverse(quatd{1, 1, 0, 0}).value() << '\n';
/// // → [0.5, (-0.5, -0, -0)]
/// @endcode
template <class T> result<quaternion<T>> try_inverse(const quaternion<T>& q) noexcept {
  if (!is_finite(q)) return error{errc::non_finite, "inverse: q has a NaN or infinite component"};
  if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0)
    return error{errc::zero_norm, "inverse: q is the zero quaternion, which has no inverse"};
  const T s2 = squared_norm(q);
  const quaternion<T> r = detail::square_sum_in_range(s2) ? conjugate(q) * (T(1) / s2) : detail::inverse_rare(q, s2);
  // Found by tests/wasm/hostile.test.js: the checked form returned inf.
  if (!is_finite(r)) return error{errc::non_finite, "inverse: the result overflows (‖q‖ is below 1/max)"};
  return r;
}

/// q⁻¹ = (1/‖q‖)² [s, −v] (sheet), so q q⁻¹ = q⁻¹ q = [1, (0, 0, 0)].
/// Right for every finite non-zero q, tiny or huge (rescaled by a power of
/// two out of the common range); for ‖q‖ near the largest finite value q⁻¹
/// is subnormal, as it should be.  Where the true inverse overflows (‖q‖
/// below ~1/max, only for q of subnormal size) the overflowing components
/// are ±inf, IEEE's rounding of the overflow (never NaN; `try_inverse`
/// reports it).  Precondition: q ≠ 0.  Fallback: the inverse of zero is zero
/// (finite, documented, as in Eigen).  NaN/inf components propagate.  For a
/// unit quaternion `conjugate` is the same and cheaper.
/// @code
/// const quatd q{1, 1, 0, 0};
/// std::cout << inverse(q) << ' ' << q * inverse(q) << '\n';
/// // → [0.5, (-0.5, -0, -0)] [1, (0, 0, 0)]
/// @endcode
template <class T> quaternion<T> inverse(const quaternion<T>& q) noexcept {
  const T s2 = squared_norm(q);
  if (detail::square_sum_in_range(s2)) return conjugate(q) * (T(1) / s2);
  return detail::inverse_rare(q, s2);
}

/// True when |‖q‖ − 1| ≤ tol.  The default tolerance suits values that went
/// through a few dozen operations.  A non-unit q does not describe an
/// isometry through the sheet's matrix M_q (sheet, note 8).
/// @code
/// std::cout << is_unit(quatd{0.6, 0, 0.8, 0}) << ' ' << is_unit(quatd{1, 0, 0, 1}) << '\n';
/// // → 1 0
/// @endcode
template <class T> bool is_unit(const quaternion<T>& q, typename quaternion<T>::value_type tol = T(16) * std::numeric_limits<T>::epsilon()) noexcept {
  return std::fabs(norm(q) - T(1)) <= tol;
}

/// Component-wise comparison within an absolute tolerance: max |aᵢ − bᵢ| ≤ tol.
/// Does not treat q and −q as equal; see `same_rotation`.
/// @code
/// const quatd q{0.6, 0, 0.8, 0};
/// std::cout << approx_equal(q, quatd{0.6, 0, 0.8000001, 0}, 1e-6) << ' ' << approx_equal(q, -q, 1e-6) << '\n';
/// // → 1 0
/// @endcode
template <class T> bool approx_equal(const quaternion<T>& a, const quaternion<T>& b, typename quaternion<T>::value_type tol) noexcept {
  return std::fabs(a.w - b.w) <= tol && std::fabs(a.x - b.x) <= tol && std::fabs(a.y - b.y) <= tol &&
         std::fabs(a.z - b.z) <= tol;
}

/// True when a and b describe the same rotation (sheet, section 4: q and −q
/// do): a ≈ b or a ≈ −b component-wise within tol.  Compare unit quaternions.
/// @code
/// const quatd q{0.6, 0, 0.8, 0};
/// std::cout << same_rotation(q, -q, 1e-12) << '\n';
/// // → 1
/// @endcode
template <class T> bool same_rotation(const quaternion<T>& a, const quaternion<T>& b, typename quaternion<T>::value_type tol) noexcept {
  return approx_equal(a, b, tol) || approx_equal(a, -b, tol);
}

/// The one representative of {q, −q} with w > 0; when w = 0 (a 180° rotation),
/// the first non-zero of x, y, z is made positive.  Signed zeros are cleared
/// to +0, so two quaternions for the same rotation have bit-identical
/// canonical forms.  Idempotent.
/// @code
/// std::cout << canonical(quatd{-0.6, 0, -0.8, 0}) << '\n';
/// // → [0.6, (0, 0.8, 0)]
/// @endcode
template <class T> constexpr quaternion<T> canonical(const quaternion<T>& q) noexcept {
  bool flip = q.w < 0;
  if (q.w == 0) flip = q.x < 0 || (q.x == 0 && (q.y < 0 || (q.y == 0 && q.z < 0)));
  const quaternion<T> r = flip ? -q : q;
  return {r.w + T(0), r.x + T(0), r.y + T(0), r.z + T(0)};  // −0 + 0 = +0
}

}  // namespace quatkit
