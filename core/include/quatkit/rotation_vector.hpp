// quatkit/rotation_vector.hpp — the rotation vector (scaled axis, "rotvec"):
// r = θ n̂, the rotation by θ = ‖r‖ radians about the unit axis n̂ = r/‖r‖
// (right-hand rule, active).  Same meaning as scipy's `as_rotvec/from_rotvec`
// and Eigen's `FromScaledAxis/toScaledAxis`; it is also exp/log of the
// quaternion restricted to rotations: q = exp([0, r/2]).
#pragma once

#include <cmath>

#include "algebra.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "vec3.hpp"

namespace quatkit {

namespace detail {
// Below this angle the Taylor series replace the closed forms.  The closed
// forms are accurate down to tiny angles too; the series exist so that θ = 0,
// subnormal θ and θ/2 underflowing to 0 give the limit, not 0/0.  Truncation
// error of the series used below, relative: θ⁸/(2·9!·2⁸)·2 ≈ 1e-8 θ⁸
// (< 3e-18 at θ = 1/16) and t¹⁰/11 (< 1e-19 at t = 1/64).
template <class T> constexpr T rotvec_exp_threshold() noexcept { return T(1) / 16; }
template <class T> constexpr T rotvec_log_threshold() noexcept { return T(1) / 64; }

// sin(θ/2)/θ = ½ − θ²/48 + θ⁴/3840 − θ⁶/645120 + …  (θ² = t2)
template <class T> constexpr T half_sinc_half_series(T t2) noexcept {
  return T(1) / 2 - t2 * (T(1) / 48 - t2 * (T(1) / 3840 - t2 * (T(1) / 645120)));
}
// atan(t)/t = 1 − t²/3 + t⁴/5 − t⁶/7 + t⁸/9 − …  (t² = t2)
template <class T> constexpr T atan_over_t_series(T t2) noexcept {
  return T(1) - t2 * (T(1) / 3 - t2 * (T(1) / 5 - t2 * (T(1) / 7 - t2 * (T(1) / 9))));
}
}  // namespace detail

/// The unit quaternion of the rotation vector r: the rotation by θ = ‖r‖
/// radians about r/‖r‖, q = [cos(θ/2), sin(θ/2) r/θ].  Any finite r is valid,
/// of any size: ‖r‖ is computed without overflow and sin/cos reduce the
/// argument exactly, so a large θ is taken modulo 4π as the rounded θ
/// dictates (r and r + 2π r/‖r‖ give q and −q: the same rotation).
/// Below θ = 1/16 the factor sin(θ/2)/θ comes from its Taylor series
/// (truncation < 3e-18 relative), so r = 0 gives the identity exactly and
/// tiny r (1e-300, subnormal) keeps full relative precision in the vector part.
/// Accuracy: a few ulp per component.  Result is unit to within ~2 ulp.
/// No failure for finite input; NaN/inf in r propagates as NaN
/// (`try_from_rotation_vector` reports it).
/// @code
/// std::cout << format(from_rotation_vector(vec3d{0, radians_from_degrees(90.0), 0}), notation::array_wxyz, 6) << '\n';
/// // → [0.707107, 0, 0.707107, 0]
/// @endcode
template <class T> quaternion<T> from_rotation_vector(const vec3<T>& r) noexcept {
  const T theta = norm(r);
  if (theta < detail::rotvec_exp_threshold<T>()) {  // false for NaN: falls through and propagates
    const T k = detail::half_sinc_half_series(theta * theta);
    return {std::cos(theta / 2), k * r.x, k * r.y, k * r.z};
  }
  // r/θ then sin(θ/2): for huge θ the alternative sin(θ/2)/θ would be subnormal.
  // ‖r‖ itself can exceed the largest finite value (up to √3 times it);
  // ‖r/2‖ cannot, so take the half angle from r/2 there (found by
  // tests/fuzz/fuzz_exp_log: (max, 0, max) in float gave NaN).
  const bool overflow = std::isinf(theta) && is_finite(r);
  const vec3<T> half = overflow ? r / T(2) : r;
  const T h = overflow ? norm(half) : theta / 2;
  const vec3<T> axis = overflow ? half / h : r / theta;
  const T s = std::sin(h);
  return {std::cos(h), s * axis.x, s * axis.y, s * axis.z};
}

/// Checked `from_rotation_vector`: errc::non_finite when a component of r is
/// NaN or infinite; otherwise the same value.
/// @code
/// std::cout << try_from_rotation_vector(vec3d{0, 0, 1e308 * 10}).has_value() << '\n';
/// // → 0
/// @endcode
template <class T> result<quaternion<T>> try_from_rotation_vector(const vec3<T>& r) noexcept {
  if (!is_finite(r)) return error{errc::non_finite, "from_rotation_vector: `r` has a NaN or infinite component"};
  return from_rotation_vector(r);
}

/// The rotation vector r = θ n̂ of the rotation q, for any non-zero q (q is
/// normalized first, so its norm does not matter).  q and −q give the same r:
/// the canonical representative (w ≥ 0, see `canonical`) is used, hence
/// ‖r‖ = θ ∈ [0, π].  At exactly θ = π (w = 0), r and −r are the same
/// rotation and `canonical`'s tie-break (first non-zero of x, y, z positive)
/// picks the sign.
/// θ = 2·atan2(‖v‖, w) — atan2, not acos, so it is well conditioned both near
/// 0 and near π (w → 0) — and r = (θ/‖v‖) v.  When t = ‖v‖/w < 1/64 the
/// factor θ/‖v‖ = (2/w)·atan(t)/t comes from the Taylor series of atan(t)/t
/// (truncation < 1e-19 relative), so the identity gives r = 0 exactly and
/// tiny rotations keep full relative precision.
/// Accuracy: a few ulp of ‖r‖ (see tests/core/test_rotation_vector.cpp).
/// Precondition: q ≠ 0.  Fallback: the zero quaternion gives r = 0 (the
/// identity), as `normalized` does.  NaN/inf components propagate as NaN.
/// @code
/// const vec3d r = to_rotation_vector(from_axis_angle(vec3d{0, 0, 1}, 0.5));
/// std::cout << r.x << ' ' << r.y << ' ' << r.z << '\n';
/// // → 0 0 0.5
/// @endcode
template <class T> vec3<T> to_rotation_vector(const quaternion<T>& q) noexcept {
  const quaternion<T> u = canonical(normalized(q));  // w ≥ 0 ⇒ θ ∈ [0, π]
  const vec3<T> v = u.vector();
  const T s = norm(v);
  if (s < detail::rotvec_log_threshold<T>() * u.w) {  // small angle, s = 0 included (w ≈ 1 here)
    const T t = s / u.w;
    const T f = (T(2) / u.w) * detail::atan_over_t_series(t * t);
    return f * v;
  }
  const T f = T(2) * std::atan2(s, u.w) / s;  // s ≥ w/64 > 0 here, or NaN
  return f * v;
}

/// Checked `to_rotation_vector`: errc::non_finite for a NaN or infinite
/// component, errc::zero_norm for the zero quaternion.
/// @code
/// std::cout << to_string(try_to_rotation_vector(quatd::zero()).error().code) << '\n';
/// // → zero_norm
/// @endcode
template <class T> result<vec3<T>> try_to_rotation_vector(const quaternion<T>& q) noexcept {
  if (!is_finite(q)) return error{errc::non_finite, "to_rotation_vector: `q` has a NaN or infinite component"};
  if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0)
    return error{errc::zero_norm, "to_rotation_vector: `q` is the zero quaternion, which is not a rotation"};
  return to_rotation_vector(q);
}

}  // namespace quatkit
