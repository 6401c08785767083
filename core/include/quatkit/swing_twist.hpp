// quatkit/swing_twist.hpp — swing–twist decomposition: q = swing · twist,
// twist a rotation about a given axis, swing a rotation about an axis
// perpendicular to it (joint limits, bone twist extraction).
#pragma once

#include <limits>

#include "algebra.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "vec3.hpp"

namespace quatkit {

/// q = swing * twist (twist applied first, about the decomposition axis).
template <class T>
struct swing_twist {
  quaternion<T> swing;
  quaternion<T> twist;
};

namespace detail {
template <class T> QUATKIT_DETAIL_RARE swing_twist<T> swing_twist_rescaled(const quaternion<T>& q, const vec3<T>& axis) noexcept;
// decompose_swing_twist for ‖q‖² in range, zero or non-finite q (the body of the public function).
template <class T> inline swing_twist<T> swing_twist_in_range(const quaternion<T>& q, const vec3<T>& axis) noexcept {
  const vec3<T> a = normalized(axis);  // zero stays zero
  if (a.x == 0 && a.y == 0 && a.z == 0) return {q, quaternion<T>::identity()};
  const T k = dot(q.vector(), a);
  const quaternion<T> p = quaternion<T>::from_scalar_vector(q.w, k * a);
  const T np = norm(p);
  if (np <= 4 * std::numeric_limits<T>::epsilon() * norm(q)) return {q, quaternion<T>::identity()};  // false for NaN
  const quaternion<T> twist = normalized(p);
  return {q * conjugate(twist), twist};
}
}  // namespace detail

/// Splits q into q = swing * twist, with twist a rotation about `axis` (any
/// non-zero length; normalized here) and swing a rotation about an axis
/// perpendicular to `axis`.
/// Algorithm: project q onto the twist axis, p = [w, (v·â) â];
/// twist = p/‖p‖ and swing = q · twist* (the closed form behind
/// "swing–twist" in e.g. Dobrowolski 2015).  Then, exactly in real
/// arithmetic, swing's vector part is ⊥ â and swing.w = ‖p‖ ≥ 0: the swing
/// is the shortest rotation taking â to q(â), with angle ≤ π; the twist
/// keeps q's sign, so swing * twist reproduces q itself, not −q.
/// q need not be unit: twist is unit and swing carries ‖q‖ (any finite
/// non-zero q: tiny or huge q is decomposed as 2^−e q, the swing scaled back
/// by 2^e; where ‖q‖ itself exceeds the largest value, swing components may
/// overflow to ±inf, which `try_decompose_swing_twist` reports).
/// Degenerate case: when the projection vanishes, ‖p‖ ≤ 4 ulp · ‖q‖ (the swing
/// is 180° to within rounding, and every twist fits), twist = identity and
/// swing = q, documented.  The twist is ill-conditioned close to that case.
/// Accuracy: recomposition and the perpendicularity of the swing to a few
/// ulp.  Precondition: axis ≠ 0.  Fallback: a zero axis gives
/// {swing = q, twist = identity}.  NaN/inf propagate as NaN.
/// @code
/// const quatd q = from_euler(std::array<double, 3>{0.4, 0.3, 0.0}, "ZYX");
/// const swing_twist<double> st = decompose_swing_twist(q, vec3d{0, 0, 1});
/// std::cout << angle(st.twist) << ' ' << same_rotation(st.swing * st.twist, q, 1e-12) << '\n';
/// // → 0.4 1
/// @endcode
template <class T> swing_twist<T> decompose_swing_twist(const quaternion<T>& q, const vec3<T>& axis) noexcept {
  if (!detail::square_sum_in_range(squared_norm(q))) return detail::swing_twist_rescaled(q, axis);
  return detail::swing_twist_in_range(q, axis);  // (not recursive: it stays inlinable)
}

namespace detail {
// ‖q‖² out of the normal range: zero and non-finite q as documented, else
// (q tiny or huge) the decomposition of 2^−e q,
// the swing scaled back by 2^e (found by tests/core/test_magnitudes.cpp: the
// projection underflowed and the twist came out as the identity).
template <class T> QUATKIT_DETAIL_RARE swing_twist<T> swing_twist_rescaled(const quaternion<T>& q, const vec3<T>& axis) noexcept {
  if (!is_finite(q) || (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0)) return swing_twist_in_range(q, axis);
  const int e = binade_exponent(q);
  const swing_twist<T> st = swing_twist_in_range(times_pow2(q, -e), axis);
  return {times_pow2(st.swing, e), st.twist};
}
}  // namespace detail

/// Checked `decompose_swing_twist`: errc::non_finite for NaN/inf in q or
/// axis and for a swing that overflows (‖q‖ near the largest value),
/// errc::zero_norm for a zero q or axis.  The degenerate 180° swing is
/// not an error (twist = identity, as documented above).
/// @code
/// std::cout << to_string(try_decompose_swing_twist(quatd::identity(), vec3d{0, 0, 0}).error().code) << '\n';
/// // → zero_norm
/// @endcode
template <class T>
result<swing_twist<T>> try_decompose_swing_twist(const quaternion<T>& q, const vec3<T>& axis) noexcept {
  if (!is_finite(q)) return error{errc::non_finite, "decompose_swing_twist: `q` has a NaN or infinite component"};
  if (!is_finite(axis)) return error{errc::non_finite, "decompose_swing_twist: `axis` has a NaN or infinite component"};
  if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0)
    return error{errc::zero_norm, "decompose_swing_twist: `q` is the zero quaternion"};
  if (axis.x == 0 && axis.y == 0 && axis.z == 0)
    return error{errc::zero_norm, "decompose_swing_twist: `axis` is the zero vector"};
  const swing_twist<T> st = decompose_swing_twist(q, axis);
  if (!is_finite(st.swing)) return error{errc::non_finite, "decompose_swing_twist: the swing overflows (it carries ‖q‖, here past the largest value)"};
  return st;
}

}  // namespace quatkit
