// quatkit/rotate.hpp — rotating a vector: v' = q v q⁻¹ (sheet, section 5).
//
// Rotations are active (the vector moves, the frame stays), right-handed
// (a positive angle about +z takes +x towards +y), on column vectors.
#pragma once

#include "algebra.hpp"
#include "vec3.hpp"

namespace quatkit {

/// v' = q v q⁻¹ for a unit q, in the fast form t = 2 (u × v),
/// v' = v + s t + u × t  (u = vector part, s = scalar part): 15 multiplies,
/// no division.  Equals `to_mat3(q) * v`.
/// Assumes ‖q‖ = 1.  For non-unit q this is M_q v: it scales and shears
/// (sheet, note 8) — use `rotate_sandwich` to rotate by q/‖q‖.
/// @code
/// // a quarter turn about +z takes +x to +y
/// const vec3d v = rotate(from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0)), vec3d{1, 0, 0});
/// std::cout << v.x << ' ' << v.y << ' ' << v.z << '\n';
/// // → 2.22045e-16 1 0
/// @endcode
template <class T> constexpr vec3<T> rotate(const quaternion<T>& q, const vec3<T>& v) noexcept {
  const vec3<T> u{q.x, q.y, q.z};
  const vec3<T> t = T(2) * cross(u, v);
  return v + q.w * t + cross(u, t);
}

namespace detail {
template <class T> QUATKIT_DETAIL_RARE vec3<T> rotate_sandwich_rare(const quaternion<T>& q, const vec3<T>& v, T s2) noexcept;
// q v q⁻¹ = u v u* with u = q/‖q‖ (no ‖q‖² overflow), for ‖q‖² = s2 in range.
template <class T> inline vec3<T> rotate_sandwich_in_range(const quaternion<T>& q, const vec3<T>& v, T s2) noexcept {
  const quaternion<T> u = q / std::sqrt(s2);
  const quaternion<T> r = u * quaternion<T>::pure(v) * conjugate(u);
  return r.vector();
}
}  // namespace detail

/// v' = q v q⁻¹ evaluated literally with two Hamilton products and the true
/// inverse, so it is a rotation (by q/‖q‖) for any finite non-zero q, tiny
/// or huge (rescaled by an exact power of two out of the common range):
/// ‖v'‖ = ‖v‖.  Precondition: q ≠ 0 (zero leaves v unchanged, as the
/// identity would).  NaN/inf components of q propagate.
/// @code
/// // a non-unit quaternion still rotates (by q/‖q‖)
/// const vec3d v = rotate_sandwich(quatd{2, 0, 0, 2}, vec3d{1, 0, 0});
/// std::cout << v.x << ' ' << v.y << ' ' << v.z << '\n';
/// // → 0 1 0
/// @endcode
template <class T> vec3<T> rotate_sandwich(const quaternion<T>& q, const vec3<T>& v) noexcept {
  const T s2 = squared_norm(q);
  if (!detail::square_sum_in_range(s2)) return detail::rotate_sandwich_rare(q, v, s2);
  return detail::rotate_sandwich_in_range(q, v, s2);  // (not recursive: it stays inlinable)
}

namespace detail {
// Zero (v unchanged), non-finite (propagates), or q scaled by 2^−e, whose
// ‖·‖² is in [1, 16): found by tests/core/test_magnitudes.cpp, where ‖q‖
// past the largest value gave u = q/inf = 0 and a zero vector.
template <class T> QUATKIT_DETAIL_RARE vec3<T> rotate_sandwich_rare(const quaternion<T>& q, const vec3<T>& v, T s2) noexcept {
  if (!is_finite(q)) return (s2 - s2) * v;  // NaN (s2 is NaN or inf)
  if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) return v;
  const quaternion<T> u = times_pow2(q, -binade_exponent(q));
  return rotate_sandwich_in_range(u, v, squared_norm(u));
}
}  // namespace detail

/// The inverse rotation applied to v: q⁻¹ v q, for unit q.
/// @code
/// const vec3d v = rotate_inverse(from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0)), vec3d{0, 1, 0});
/// std::cout << v.x << ' ' << v.y << ' ' << v.z << '\n';
/// // → 1 2.22045e-16 0
/// @endcode
template <class T> constexpr vec3<T> rotate_inverse(const quaternion<T>& q, const vec3<T>& v) noexcept {
  return rotate(conjugate(q), v);
}

}  // namespace quatkit
