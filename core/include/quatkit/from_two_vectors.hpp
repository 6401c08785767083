// quatkit/from_two_vectors.hpp — the minimal (shortest-arc) rotation that
// takes one direction to another.
#pragma once

#include <cmath>

#include "algebra.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "vec3.hpp"

namespace quatkit {

namespace detail {
// A unit vector perpendicular to the unit vector u, chosen deterministically:
// the basis axis e_k of the smallest |u_k| (the first on ties, order x, y, z),
// made perpendicular to u by one Gram–Schmidt step, e_k − u_k u, normalized.
// |u_k| ≤ 1/√3, so ‖e_k − u_k u‖ ≥ √(2/3): no cancellation.
template <class T> vec3<T> two_vectors_perpendicular(const vec3<T>& u) noexcept {
  const T ax = std::fabs(u.x), ay = std::fabs(u.y), az = std::fabs(u.z);
  vec3<T> e{0, 0, 0};
  T uk = 0;
  if (ax <= ay && ax <= az) {
    e.x = 1;
    uk = u.x;
  } else if (ay <= az) {
    e.y = 1;
    uk = u.y;
  } else {
    e.z = 1;
    uk = u.z;
  }
  return normalized(e - uk * u);
}
}  // namespace detail

/// The minimal rotation q (smallest angle, axis ⊥ both vectors) with
/// rotate(q, from/‖from‖) = to/‖to‖.  Any non-zero lengths; unit result.
///
/// Algorithm: with u, v the unit directions, s = u + v and d = v − u
/// (‖s‖ = 2cos(θ/2), ‖d‖ = 2sin(θ/2), θ the angle between them),
///     q = [‖s‖/2, (‖d‖/2) n̂],   n̂ = the direction of u × v,
/// i.e. the half-way-vector construction (q = [u·h, u × h] with h = s/‖s‖)
/// rewritten so that nothing cancels: u × v is evaluated as u × s when the
/// vectors are more than 90° apart and as u × d otherwise (both equal u × v;
/// the short vector s or d is obtained from u and v without cancellation),
/// and cos(θ/2), sin(θ/2) are lengths, not 1 + u·v.  So the result stays
/// accurate 1e-9 rad from parallel or anti-parallel (where [1 + u·v, u × v]
/// loses everything): rotate(q, u) = v to a few ulp for every input.
/// Near anti-parallel the axis follows the small component of `to`
/// perpendicular to `from` — the problem is ill-conditioned there, and the
/// result is the exact minimal rotation of the given (rounded) directions.
///
/// Special cases: parallel (u = v after normalization) → the identity;
/// exactly anti-parallel (u = −v) → 180° about a deterministic axis ⊥ from:
/// the basis axis e_k of the smallest |from_k| (first of x, y, z on ties)
/// minus its projection on from, normalized — e.g. from = ±x → axis +y,
/// from = ±y or ±z → axis +x; the result is [0, axis].
/// Precondition: from, to ≠ 0.  Fallback: a zero vector gives the identity.
/// NaN/inf propagate as NaN (`try_from_two_vectors` reports them).
/// @code
/// const vec3d v = rotate(from_two_vectors(vec3d{1, 0, 0}, vec3d{0, 0, 5}), vec3d{1, 0, 0});
/// std::cout << v.x << ' ' << v.y << ' ' << v.z << '\n';
/// // → -2.22045e-16 0 1
/// @endcode
template <class T> quaternion<T> from_two_vectors(const vec3<T>& from, const vec3<T>& to) noexcept {
  const vec3<T> u = normalized(from), v = normalized(to);  // rescaled: full precision for huge and subnormal input
  if ((u.x == 0 && u.y == 0 && u.z == 0) || (v.x == 0 && v.y == 0 && v.z == 0)) return quaternion<T>::identity();
  const vec3<T> s = u + v, d = v - u;
  const T c = norm(s), sn = norm(d);  // 2 cos(θ/2), 2 sin(θ/2)
  const vec3<T> a = c < sn ? cross(u, s) : cross(u, d);
  if (a.x == 0 && a.y == 0 && a.z == 0) {  // collinear: no axis from the data
    if (c < sn) return quaternion<T>::pure(detail::two_vectors_perpendicular(u));
    return quaternion<T>::identity();
  }
  const vec3<T> n = normalized(a);
  return normalized(quaternion<T>::from_scalar_vector(c, sn * n));  // c² + sn² = 4: the ½ cancels
}

/// Checked `from_two_vectors`: errc::non_finite or errc::zero_norm, the
/// message naming the argument ("from_two_vectors: `from` is the zero vector").
/// @code
/// std::cout << to_string(try_from_two_vectors(vec3d{0, 0, 0}, vec3d{1, 0, 0}).error().code) << '\n';
/// // → zero_norm
/// @endcode
template <class T> result<quaternion<T>> try_from_two_vectors(const vec3<T>& from, const vec3<T>& to) noexcept {
  if (!is_finite(from)) return error{errc::non_finite, "from_two_vectors: `from` has a NaN or infinite component"};
  if (!is_finite(to)) return error{errc::non_finite, "from_two_vectors: `to` has a NaN or infinite component"};
  if (from.x == 0 && from.y == 0 && from.z == 0) return error{errc::zero_norm, "from_two_vectors: `from` is the zero vector"};
  if (to.x == 0 && to.y == 0 && to.z == 0) return error{errc::zero_norm, "from_two_vectors: `to` is the zero vector"};
  return from_two_vectors(from, to);
}

}  // namespace quatkit
