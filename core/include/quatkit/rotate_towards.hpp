// quatkit/rotate_towards.hpp — turning an orientation towards a target by at
// most a given angle per call: the "rotate towards" of three.js
// (Quaternion.rotateTowards(q, step)), Unity (Quaternion.RotateTowards(from,
// to, maxDegreesDelta)) and glam (Quat::rotate_towards), in radians.
#pragma once

#include <cmath>

#include "algebra.hpp"
#include "angular_distance.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "slerp.hpp"

namespace quatkit {

/// `from` turned towards `to` by the rotation angle min(max_angle, θ), along
/// the shortest path, where θ = angular_distance(from, to) ∈ [0, π]:
///   slerp(from, to, max_angle / θ, arc::shortest)  when 0 < max_angle < θ,
///   normalized(to), signed so that dot(from, ·) ≥ 0  when max_angle ≥ θ,
///   normalized(from)                                when max_angle ≤ 0.
/// Never overshoots: the angle from `from` to the result is
/// min(max_angle, θ) (to rounding) and the angle left to `to` is
/// θ − min(max_angle, θ) ≥ 0, so repeated calls reach `to` exactly and stay.
/// Radians; max_angle is a rotation angle (the one three.js, Unity and glam
/// take), not the quaternion's half angle.
///
/// Semantics against the anchors: for max_angle ≥ 0 this is what three.js,
/// Unity and glam do (three.js and Unity return `to` at or past the target).
/// A negative max_angle returns `from` here — it never moves away — whereas
/// Unity and glam document that a negative step moves away from `to` (until
/// opposite) and three.js extrapolates its slerp backwards.  Negate the
/// target's direction explicitly if moving away is wanted.
/// Any non-zero inputs (normalized first); the result is unit.
/// Fallback: a zero input counts as the identity.  NaN propagates.
/// @code
/// // turn at most 10° per call towards a target 25° away
/// const quatd target = from_axis_angle(vec3d{0, 1, 0}, radians_from_degrees(25.0));
/// quatd q = quatd::identity();
/// for (int frame = 0; frame < 3; ++frame) {
///   q = rotate_towards(q, target, radians_from_degrees(10.0));
///   std::cout << degrees_from_radians(angle(q)) << ' ';
/// }
/// std::cout << '\n';
/// // → 10 20 25
/// @endcode
template <class T>
quaternion<T> rotate_towards(const quaternion<T>& from, const quaternion<T>& to, typename quaternion<T>::value_type max_angle) noexcept {
  const quaternion<T> a = normalized(from);
  if (std::isnan(max_angle)) return max_angle * a;
  if (!(max_angle > 0)) return a;
  const T theta = angular_distance(a, to);
  if (max_angle >= theta) return detail::slerp_choose_arc(a, normalized(to), arc::shortest);
  return slerp(a, to, max_angle / theta, arc::shortest);
}

/// rotate_towards, checked: errc::non_finite for NaN/inf in a quaternion or
/// a NaN max_angle (+inf is accepted: no limit), errc::zero_norm for a zero
/// quaternion.
/// @code
/// std::cout << to_string(try_rotate_towards(quatd::identity(), quatd::identity(), 0.0 / 0.0).error().code) << '\n';
/// // → non_finite
/// @endcode
template <class T>
result<quaternion<T>> try_rotate_towards(const quaternion<T>& from, const quaternion<T>& to,
                                         typename quaternion<T>::value_type max_angle) noexcept {
  if (!is_finite(from)) return error{errc::non_finite, "rotate_towards: `from` has a NaN or infinite component"};
  if (!is_finite(to)) return error{errc::non_finite, "rotate_towards: `to` has a NaN or infinite component"};
  if (std::isnan(max_angle)) return error{errc::non_finite, "rotate_towards: `max_angle` is NaN"};
  if (detail::slerp_is_zero(from)) return error{errc::zero_norm, "rotate_towards: `from` is the zero quaternion"};
  if (detail::slerp_is_zero(to)) return error{errc::zero_norm, "rotate_towards: `to` is the zero quaternion"};
  return rotate_towards(from, to, max_angle);
}

}  // namespace quatkit
