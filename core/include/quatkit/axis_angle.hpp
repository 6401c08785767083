// quatkit/axis_angle.hpp — rotation by an angle about an axis (sheet, section 5):
// Rot_[θ, (x, y, z)] = [cos(θ/2), sin(θ/2) (x, y, z)].  Radians; right-hand rule.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "algebra.hpp"
#include "result.hpp"
#include "vec3.hpp"

namespace quatkit {

/// An axis (unit vector) and an angle in radians, right-hand rule.
template <class T>
struct axis_angle {
  vec3<T> axis{1, 0, 0};
  T angle = 0;
};

/// The rotation by `angle` radians about `axis` (any non-zero length).
/// Precondition: axis ≠ 0.  Fallback: a zero axis gives the identity.
/// @code
/// std::cout << from_axis_angle(vec3d{0, 0, 2}, radians_from_degrees(90.0)) << '\n';
/// // → [0.7071067811865476, (0, 0, 0.7071067811865475)]
/// @endcode
template <class T> quaternion<T> from_axis_angle(const vec3<T>& axis, T angle) noexcept {
  if (axis.x == 0 && axis.y == 0 && axis.z == 0) return quaternion<T>::identity();
  const vec3<T> u = normalized(axis);
  const T h = angle / 2;
  return quaternion<T>::from_scalar_vector(std::cos(h), std::sin(h) * u);
}

/// The rotation by `angle` radians about `axis` (normalized here, so any
/// non-zero length will do).  Checked: errc::zero_norm for a zero axis,
/// errc::non_finite for NaN/inf input.
/// @code
/// const auto r = try_from_axis_angle(vec3d{0, 0, 0}, 1.0);
/// std::cout << r.has_value() << ' ' << r.error().message << '\n';
/// // → 0 from_axis_angle: axis is the zero vector
/// @endcode
template <class T> result<quaternion<T>> try_from_axis_angle(const vec3<T>& axis, T angle) noexcept {
  if (!is_finite(axis) || !std::isfinite(angle))
    return error{errc::non_finite, "from_axis_angle: axis or angle has a NaN or infinite component"};
  if (axis.x == 0 && axis.y == 0 && axis.z == 0) return error{errc::zero_norm, "from_axis_angle: axis is the zero vector"};
  return from_axis_angle(axis, angle);
}

/// `from_axis_angle` / `try_from_axis_angle` with an angle of another
/// arithmetic type than the axis, e.g. `from_axis_angle(vec3f{0, 0, 1}, 0.5)`:
/// the angle is converted to the axis's scalar type (the result is a
/// quaternion of that type, never promoted).  A braced axis,
/// `from_axis_angle({0, 0, 1}, 0.5f)`, takes the angle's type.
template <class T, class A, std::enable_if_t<std::is_arithmetic<A>::value && !std::is_same<A, T>::value, int> = 0>
quaternion<T> from_axis_angle(const vec3<T>& axis, A angle) noexcept {
  return from_axis_angle(axis, static_cast<T>(angle));
}
template <class T, class A, std::enable_if_t<std::is_arithmetic<A>::value && !std::is_same<A, T>::value, int> = 0>
result<quaternion<T>> try_from_axis_angle(const vec3<T>& axis, A angle) noexcept {
  return try_from_axis_angle(axis, static_cast<T>(angle));
}

namespace detail {
template <class T> QUATKIT_DETAIL_RARE axis_angle<T> to_axis_angle_rescaled(const quaternion<T>& q) noexcept;
// to_axis_angle for ‖q‖² in range, zero or non-finite q (the body of the public function).
template <class T> inline axis_angle<T> to_axis_angle_in_range(const quaternion<T>& q) noexcept {
  const vec3<T> v = q.vector();
  const T vn = norm(v);
  if (vn == 0) return {};
  const T sign = std::signbit(q.w) ? T(-1) : T(1);
  if (vn < std::numeric_limits<T>::min()) {
    // A subnormal ‖v‖ keeps few bits and 1/‖v‖ overflows (a NaN axis; found
    // by tests/wasm/hostile.test.js): v scaled by an exact power of two 2^−e
    // gives the axis, and the angle is 2·atan2(‖2^−e v‖, 2^−e |s|), or
    // 2·2^e ‖2^−e v‖/|s| when 2^−e |s| overflows (then the angle is tiny).
    const int e = std::ilogb(std::fmax(std::fmax(std::fabs(v.x), std::fabs(v.y)), std::fabs(v.z)));
    const vec3<T> u{std::ldexp(v.x, -e), std::ldexp(v.y, -e), std::ldexp(v.z, -e)};
    const T nu = norm(u), ws = std::ldexp(std::fabs(q.w), -e);
    const T half = std::isinf(ws) ? std::ldexp(nu / std::fabs(q.w), e) : std::atan2(nu, ws);
    return {(sign / nu) * u, 2 * half};
  }
  return {(sign / vn) * v, 2 * std::atan2(vn, std::fabs(q.w))};
}
}  // namespace detail

/// Angle and unit axis of the rotation q (any finite non-zero q, tiny or
/// huge; the norm cancels).
/// The angle is 2·atan2(‖v‖, |s|) ∈ [0, π] — atan2, not acos, so it stays
/// accurate near 0 and needs no clamping; the axis is flipped with s so that
/// q and −q give the same answer.  For the identity (angle 0) the axis is
/// the conventional (1, 0, 0).  Zero q gives angle 0 about (1, 0, 0).
/// @code
/// const auto aa = to_axis_angle(quatd{0.5, 0.5, 0.5, 0.5});
/// std::cout << aa.axis.x << ' ' << aa.axis.y << ' ' << aa.axis.z << ' ' << degrees_from_radians(aa.angle) << '\n';
/// // → 0.57735 0.57735 0.57735 120
/// @endcode
template <class T> axis_angle<T> to_axis_angle(const quaternion<T>& q) noexcept {
  // ‖q‖² out of the normal range (‖v‖ overflowing to inf gave the angle π for
  // 120° near the largest value; found by tests/core/test_magnitudes.cpp):
  // the angle and axis of 2^−e q, the same rotation.
  if (!detail::square_sum_in_range(squared_norm(q)) && is_finite(q) && !(q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0))
    return detail::to_axis_angle_rescaled(q);
  return detail::to_axis_angle_in_range(q);  // (not recursive: it stays inlinable)
}

namespace detail {
template <class T> QUATKIT_DETAIL_RARE axis_angle<T> to_axis_angle_rescaled(const quaternion<T>& q) noexcept {
  return to_axis_angle_in_range(times_pow2(q, -binade_exponent(q)));
}
}  // namespace detail

/// The rotation angle of q in [0, π]: 2·atan2(‖v‖, |s|) (as `to_axis_angle`
/// computes it, also for a subnormal ‖v‖ and for q tiny or huge).
/// @code
/// std::cout << degrees_from_radians(angle(quatd{0.5, 0.5, 0.5, 0.5})) << '\n';
/// // → 120
/// @endcode
template <class T> T angle(const quaternion<T>& q) noexcept {
  if (!detail::square_sum_in_range(squared_norm(q)) && is_finite(q) && !(q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0))
    return detail::to_axis_angle_rescaled(q).angle;
  const T vn = norm(q.vector());
  if (vn != 0 && vn < std::numeric_limits<T>::min()) return detail::to_axis_angle_in_range(q).angle;
  return 2 * std::atan2(vn, std::fabs(q.w));
}

/// Convenience for user interfaces: degrees → radians (the library itself is radians only).
/// Floating-point in, the same type out; an integer (`radians_from_degrees(90)`) gives a double.
/// @code
/// std::cout << radians_from_degrees(180.0) << ' ' << radians_from_degrees(90) << '\n';
/// // → 3.14159 1.5708
/// @endcode
template <class T, std::enable_if_t<std::is_floating_point<T>::value, int> = 0>
constexpr T radians_from_degrees(T degrees) noexcept { return degrees * (T(3.14159265358979323846264338327950288L) / 180); }
/// radians · 180/π (an integer argument gives a double).
/// @code
/// std::cout << degrees_from_radians(1.0) << '\n';
/// // → 57.2958
/// @endcode
template <class T, std::enable_if_t<std::is_floating_point<T>::value, int> = 0>
constexpr T degrees_from_radians(T radians) noexcept { return radians * (180 / T(3.14159265358979323846264338327950288L)); }
template <class I, std::enable_if_t<std::is_integral<I>::value, int> = 0>
constexpr double radians_from_degrees(I degrees) noexcept { return radians_from_degrees(static_cast<double>(degrees)); }
template <class I, std::enable_if_t<std::is_integral<I>::value, int> = 0>
constexpr double degrees_from_radians(I radians) noexcept { return degrees_from_radians(static_cast<double>(radians)); }

}  // namespace quatkit
