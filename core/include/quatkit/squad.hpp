// quatkit/squad.hpp — spherical quadrangle interpolation (Shoemake's squad):
// a C¹ curve of rotations through a sequence of key rotations.
//
// Shoemake, "Quaternion calculus and fast animation", SIGGRAPH 1987 course
// notes; the C¹ property of the control points below is shown in Dam, Koch &
// Lillholm, "Quaternions, interpolation and animation", DIKU TR-98/5 (1998).
#pragma once

#include <cmath>
#include <limits>
#include <cstddef>

#include "algebra.hpp"
#include "exp_log.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "slerp.hpp"

namespace quatkit {

namespace detail {
template <class T> quaternion<T> squad_align(const quaternion<T>& reference, const quaternion<T>& q) noexcept {
  return dot(reference, q) < 0 ? -q : q;
}
}  // namespace detail

/// squad(q₁, q₂, s₁, s₂, t) = slerp(slerp(q₁, q₂, t), slerp(s₁, s₂, t), 2t(1 − t)),
/// the segment from q₁ (t = 0) to q₂ (t = 1) shaped by the control points s₁, s₂.
///
/// All three slerps use arc::as_given: squad does not flip signs, so the key
/// sequence must be sign-consistent first (dot(q₁, q₂) ≥ 0 for the short way;
/// `squad_keys` and `make_sign_consistent` do it).  Inputs need not be unit
/// (slerp normalizes them); the result is unit.  With s₁ = q₁ and s₂ = q₂ it
/// is slerp(q₁, q₂, t).  Passes through q₁ and q₂ (to rounding; not bitwise).
/// Precondition: no zero input (fallback: slerp's, a zero is the identity);
/// NaN/inf propagates.
/// @code
/// quatd k[3] = {quatd::identity(), from_axis_angle(vec3d{0, 0, 1}, 1.0), from_axis_angle(vec3d{0, 0, 1}, 2.0)};
/// const quatd s1 = squad_control_point(k[0], k[0], k[1]);
/// const quatd s2 = squad_control_point(k[0], k[1], k[2]);
/// std::cout << angle(squad(k[0], k[1], s1, s2, 0.5)) << '\n';
/// // → 0.4375
/// @endcode
template <class T>
quaternion<T> squad(const quaternion<T>& q1, const quaternion<T>& q2, const quaternion<T>& s1, const quaternion<T>& s2,
                    typename quaternion<T>::value_type t) noexcept {
  // 2t(1 − t) overflows to −inf for |t| beyond ~√(max/2), and slerp at −inf is
  // NaN; the most negative finite parameter takes slerp's documented fallback
  // for an overflowing angle instead (found by tests/wasm/hostile.test.js).
  T h = 2 * t * (1 - t);
  if (std::isinf(h) && std::isfinite(t)) h = std::numeric_limits<T>::lowest();
  return slerp(slerp(q1, q2, t, arc::as_given), slerp(s1, s2, t, arc::as_given), h, arc::as_given);
}

/// squad(q₁, q₂, s₁, s₂, t), checked: errc::non_finite for NaN/inf in any
/// input or t, errc::zero_norm for a zero quaternion.
/// @code
/// const quatd q = quatd::identity();
/// std::cout << to_string(try_squad(q, quatd::zero(), q, q, 0.5).error().code) << '\n';
/// // → zero_norm
/// @endcode
template <class T>
result<quaternion<T>> try_squad(const quaternion<T>& q1, const quaternion<T>& q2, const quaternion<T>& s1,
                                const quaternion<T>& s2, typename quaternion<T>::value_type t) noexcept {
  if (!is_finite(q1) || !is_finite(q2) || !is_finite(s1) || !is_finite(s2))
    return error{errc::non_finite, "squad: a key or control point has a NaN or infinite component"};
  if (!std::isfinite(t)) return error{errc::non_finite, "squad: `t` is NaN or infinite"};
  if (detail::slerp_is_zero(q1) || detail::slerp_is_zero(q2) || detail::slerp_is_zero(s1) || detail::slerp_is_zero(s2))
    return error{errc::zero_norm, "squad: a key or control point is the zero quaternion"};
  return squad(q1, q2, s1, s2, t);
}

/// Shoemake's inner control point at key q with neighbours q_prev, q_next:
///   s = q · exp(−(log(q⁻¹ q_next) + log(q⁻¹ q_prev)) / 4),
/// which makes consecutive squad segments meet with equal first derivatives (C¹).
/// All three inputs are normalized, and the neighbours are first replaced by
/// ±themselves so that dot(q, ·) ≥ 0 (the same rotations, the short way from q),
/// so every log is of a rotation of at most 180°.  The result is unit and has
/// the sign of q (dot(q, s) > 0).  For keys evenly spaced on one great circle,
/// s = q.  End keys: pass q_prev = q (or q_next = q), i.e. duplicate the end key.
/// Precondition: no zero input (fallback: identity, via `normalized`).
/// @code
/// // keys evenly spaced on one axis: the control point is the key itself
/// const quatd k1 = from_axis_angle(vec3d{0, 0, 1}, 1.0);
/// const quatd s = squad_control_point(quatd::identity(), k1, from_axis_angle(vec3d{0, 0, 1}, 2.0));
/// std::cout << same_rotation(s, k1, 1e-12) << '\n';
/// // → 1
/// @endcode
template <class T>
quaternion<T> squad_control_point(const quaternion<T>& q_prev, const quaternion<T>& q, const quaternion<T>& q_next) noexcept {
  const quaternion<T> c = normalized(q);
  const quaternion<T> n = detail::squad_align(c, normalized(q_next));
  const quaternion<T> p = detail::squad_align(c, normalized(q_prev));
  const quaternion<T> ci = conjugate(c);  // the inverse of a unit quaternion
  quaternion<T> l = log(ci * n) + log(ci * p);
  l.w = 0;  // ln of a unit norm: 0, up to rounding that would only rescale s
  return normalized(c * exp(T(-0.25) * l));
}

/// squad_control_point, checked: errc::non_finite / errc::zero_norm for a bad input.
/// @code
/// const quatd q = quatd::identity();
/// std::cout << try_squad_control_point(q, q, q).value() << '\n';
/// // → [1, (0, 0, 0)]
/// @endcode
template <class T>
result<quaternion<T>> try_squad_control_point(const quaternion<T>& q_prev, const quaternion<T>& q,
                                              const quaternion<T>& q_next) noexcept {
  if (!is_finite(q_prev) || !is_finite(q) || !is_finite(q_next))
    return error{errc::non_finite, "squad_control_point: an input has a NaN or infinite component"};
  if (detail::slerp_is_zero(q_prev) || detail::slerp_is_zero(q) || detail::slerp_is_zero(q_next))
    return error{errc::zero_norm, "squad_control_point: an input is the zero quaternion"};
  return squad_control_point(q_prev, q, q_next);
}

/// Flips keys[i] to −keys[i] where needed so that dot(keys[i−1], keys[i]) ≥ 0
/// for every i (same rotations, each step the short way).  In place; no allocation.
/// @code
/// const quatd q = from_axis_angle(vec3d{0, 0, 1}, 0.1);
/// std::vector<quatd> keys = {q, -q, q};
/// make_sign_consistent(keys.data(), keys.size());
/// for (const quatd& k : keys) std::cout << (k.w > 0) << ' ';
/// std::cout << '\n';
/// // → 1 1 1
/// @endcode
template <class T> void make_sign_consistent(quaternion<T>* keys, std::size_t count) noexcept {
  for (std::size_t i = 1; i < count; ++i) keys[i] = detail::squad_align(keys[i - 1], keys[i]);
}

/// The squad spline through keys[0 .. count−1], evaluated on the segment from
/// keys[i] (t = 0) to keys[i+1] (t = 1), uniform parameter per segment:
///   squad(k₁, k₂, squad_control_point(k₀, k₁, k₂), squad_control_point(k₁, k₂, k₃), t)
/// with k₀…k₃ = keys[i−1 .. i+2] normalized and each sign-aligned to its
/// predecessor (k₁ keeps its sign).  End conditions: the end keys are
/// duplicated (k₀ = k₁ when i = 0, k₃ = k₂ when i + 1 = count − 1), so the end
/// control point is q·exp(−log(q⁻¹ q_neighbour)/4).
///
/// The curve passes through every key and is C¹ as a curve of rotations.  As
/// a curve of quaternions it is continuous (C¹) at keys[i] only if the keys are
/// sign-consistent (`make_sign_consistent`); otherwise the segments meet at
/// ±keys[i], the same rotation.  Keys need not be unit; the result is unit.
///
/// Fallbacks: count = 0 gives the identity; count = 1 gives normalized(keys[0]);
/// i ≥ count − 1 is clamped to the last segment, i = count − 2.  A zero key is
/// taken as the identity.  NaN/inf propagates.  `try_squad_keys` reports all.
/// @code
/// const std::vector<quatd> keys = {quatd::identity(), from_axis_angle(vec3d{0, 0, 1}, 1.0), from_axis_angle(vec3d{0, 0, 1}, 2.0)};
/// std::cout << angle(squad_keys(keys.data(), keys.size(), 1, 0.5)) << '\n';
/// // → 1.5625
/// @endcode
template <class T>
quaternion<T> squad_keys(const quaternion<T>* keys, std::size_t count, std::size_t i,
                         typename quaternion<T>::value_type t) noexcept {
  if (count == 0) return quaternion<T>::identity();
  if (count == 1) return normalized(keys[0]);
  if (i > count - 2) i = count - 2;
  const quaternion<T> k1 = normalized(keys[i]);
  const quaternion<T> k2 = detail::squad_align(k1, normalized(keys[i + 1]));
  const quaternion<T> k0 = i > 0 ? detail::squad_align(k1, normalized(keys[i - 1])) : k1;
  const quaternion<T> k3 = i + 2 < count ? detail::squad_align(k2, normalized(keys[i + 2])) : k2;
  return squad(k1, k2, squad_control_point(k0, k1, k2), squad_control_point(k1, k2, k3), t);
}

/// squad_keys, checked: errc::empty_input for count = 0 (or keys = nullptr),
/// errc::invalid_argument for count = 1 (no segment) or i ≥ count − 1,
/// errc::non_finite for a non-finite t or a NaN/inf among the keys used
/// (keys[i−1 .. i+2]), errc::zero_norm for a zero key among them.
/// @code
/// std::cout << to_string(try_squad_keys<double>(nullptr, 0, 0, 0.5).error().code) << '\n';
/// // → empty_input
/// @endcode
template <class T>
result<quaternion<T>> try_squad_keys(const quaternion<T>* keys, std::size_t count, std::size_t i,
                                     typename quaternion<T>::value_type t) noexcept {
  if (keys == nullptr || count == 0) return error{errc::empty_input, "squad_keys: `keys` is empty"};
  if (count == 1) return error{errc::invalid_argument, "squad_keys: one key has no segment to interpolate"};
  if (i >= count - 1) return error{errc::invalid_argument, "squad_keys: segment index `i` must be < count - 1"};
  if (!std::isfinite(t)) return error{errc::non_finite, "squad_keys: `t` is NaN or infinite"};
  const std::size_t lo = i > 0 ? i - 1 : 0, hi = i + 2 < count ? i + 2 : count - 1;
  for (std::size_t j = lo; j <= hi; ++j) {
    if (!is_finite(keys[j])) return error{errc::non_finite, "squad_keys: a key has a NaN or infinite component"};
    if (detail::slerp_is_zero(keys[j])) return error{errc::zero_norm, "squad_keys: a key is the zero quaternion"};
  }
  return squad_keys(keys, count, i, t);
}

}  // namespace quatkit
