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
template <class T> constexpr vec3<T> rotate(const quaternion<T>& q, const vec3<T>& v) noexcept {
  const vec3<T> u{q.x, q.y, q.z};
  const vec3<T> t = T(2) * cross(u, v);
  return v + q.w * t + cross(u, t);
}

/// v' = q v q⁻¹ evaluated literally with two Hamilton products and the true
/// inverse, so it is a rotation (by q/‖q‖) for any non-zero q: ‖v'‖ = ‖v‖.
/// Precondition: q ≠ 0 (zero leaves v unchanged, as the identity would).
template <class T> vec3<T> rotate_sandwich(const quaternion<T>& q, const vec3<T>& v) noexcept {
  const T n = norm(q);
  if (!(n > 0)) return is_finite(q) ? v : vec3<T>{n * v.x, n * v.y, n * v.z};
  const quaternion<T> u = q / n;  // q v q⁻¹ = u v u* with u = q/‖q‖, no ‖q‖² overflow
  const quaternion<T> r = u * quaternion<T>::pure(v) * conjugate(u);
  return r.vector();
}

/// The inverse rotation applied to v: q⁻¹ v q, for unit q.
template <class T> constexpr vec3<T> rotate_inverse(const quaternion<T>& q, const vec3<T>& v) noexcept {
  return rotate(conjugate(q), v);
}

}  // namespace quatkit
