// quatkit/angular_distance.hpp — the angle between two orientations.
#pragma once

#include <cmath>

#include "algebra.hpp"
#include "quaternion.hpp"
#include "result.hpp"

namespace quatkit {

/// The angle in [0, π] of the rotation a⁻¹b that takes orientation a to
/// orientation b: the geodesic distance on SO(3).  Symmetric, and invariant
/// under a → −a and b → −b (q and −q are the same rotation).
///
/// Any non-zero a and b: both are normalized first, so their norms do not
/// matter.  With p = a/‖a‖ and r = ±b/‖b‖ on the same hemisphere as p
/// (p·r ≥ 0), the 4-D angle α between p and r satisfies ‖p − r‖ = 2 sin(α/2),
/// ‖p + r‖ = 2 cos(α/2), and the rotation angle is 2α:
///
///     θ = 4·atan2(‖p − r‖, ‖p + r‖)
///
/// (note the 4: 2·atan2(…) would be α, half the rotation angle).  No acos of
/// p·r, so no clamping and no loss near θ = 0, where acos loses half the
/// digits; near θ = π both norms are ≈ √2 and atan2 is well conditioned.
/// Accuracy: a few ulp absolute; relative accuracy at tiny θ is limited only
/// by how exactly a and b themselves are known (exact inputs 1e-9 rad apart
/// give 1e-9 to full precision).  Precondition: a, b ≠ 0.  Fallback: a zero
/// input counts as the identity (as `normalized`).  NaN/inf propagate as NaN.
/// @code
/// const quatd a = from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(10.0));
/// const quatd b = from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(350.0));
/// std::cout << degrees_from_radians(angular_distance(a, b)) << '\n';
/// // → 20
/// @endcode
template <class T> T angular_distance(const quaternion<T>& a, const quaternion<T>& b) noexcept {
  const quaternion<T> p = normalized(a);
  quaternion<T> r = normalized(b);
  if (dot(p, r) < 0) r = -r;
  return T(4) * std::atan2(norm(p - r), norm(p + r));
}

/// Checked `angular_distance`: errc::non_finite for NaN/inf components,
/// errc::zero_norm for a zero quaternion; the message names `a` or `b`.
/// @code
/// std::cout << to_string(try_angular_distance(quatd::identity(), quatd::zero()).error().code) << '\n';
/// // → zero_norm
/// @endcode
template <class T> result<T> try_angular_distance(const quaternion<T>& a, const quaternion<T>& b) noexcept {
  if (!is_finite(a)) return error{errc::non_finite, "angular_distance: `a` has a NaN or infinite component"};
  if (!is_finite(b)) return error{errc::non_finite, "angular_distance: `b` has a NaN or infinite component"};
  if (a.w == 0 && a.x == 0 && a.y == 0 && a.z == 0) return error{errc::zero_norm, "angular_distance: `a` is the zero quaternion"};
  if (b.w == 0 && b.x == 0 && b.y == 0 && b.z == 0) return error{errc::zero_norm, "angular_distance: `b` is the zero quaternion"};
  return angular_distance(a, b);
}

}  // namespace quatkit
