// quatkit/screw.hpp — screw motion: every rigid motion is a rotation by an
// angle about a line together with a slide along it (Chasles).  Screw
// parameters, SE(3) exponential coordinates and ScLERP, all through the
// dual-quaternion logarithm and exponential of dual_quaternion.hpp.
//
// Exponential coordinates follow scipy 1.16's RigidTransform
// (from_exp_coords / as_exp_coords): a 6-vector ξ = [rx, ry, rz, vx, vy, vz],
// rotation-vector part first, with T = expm(τ), τ = [[ω]×, v; 0, 0] for
// ω = (rx, ry, rz), v = (vx, vy, vz).  The logarithm is the principal one
// (‖ω‖ ≤ π).  In dual quaternions, from_pose(p) = exp(½ (ω + ε v)).
//
// Screw parameters of ξ: angle θ = ‖ω‖, unit direction l = ω/θ, displacement
// d = l·v along the axis, moment m = (v − d l)/θ = p × l for any point p of
// the axis (Plücker coordinates (l, m) of the line), pitch h = d/θ.  So
// ξ = (θ l, d l + θ m) and the dual quaternion is
// cos(θ̂/2) + sin(θ̂/2)(l + ε m) with the dual angle θ̂ = θ + ε d.
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include "dual_quaternion.hpp"
#include "pose.hpp"
#include "result.hpp"
#include "vec3.hpp"

namespace quatkit {

/// A screw motion: rotate by `angle` (radians, right-hand rule about
/// `direction`) about the line with unit `direction` and moment `moment`
/// (m = p × l for a point p on it, m ⊥ l), and slide `displacement` along
/// `direction`.  A pure translation has angle 0, moment 0 and the unit
/// direction of travel; the identity is angle 0, displacement 0 about
/// direction (1, 0, 0) (to_axis_angle's convention).
template <class T>
struct screw_motion {
  vec3<T> direction{1, 0, 0};
  vec3<T> moment{};
  T angle = 0;
  T displacement = 0;
};

/// Exponential coordinates [rx, ry, rz, vx, vy, vz] (scipy's order).
template <class T> using exp_coords = std::array<T, 6>;

/// The pitch d/θ (distance slid per radian).  A pure translation (θ = 0,
/// d ≠ 0) has infinite pitch: +inf (the sign of d is carried by the
/// direction); the identity has pitch 0.  Never NaN for finite input.
/// @code
/// // a quarter turn that slides 2 along its axis: pitch 2 / (π/2)
/// const screw_motion<double> s{vec3d{0, 0, 1}, vec3d{0, 0, 0}, radians_from_degrees(90.0), 2.0};
/// std::cout << pitch(s) << '\n';
/// // → 1.27324
/// @endcode
template <class T> T pitch(const screw_motion<T>& s) noexcept {
  if (s.angle == 0) return s.displacement == 0 ? T(0) : std::numeric_limits<T>::infinity();
  return s.displacement / s.angle;
}

/// The exponential coordinates of a pose (scipy's as_exp_coords): twice the
/// pure parts of the dual-quaternion logarithm (short side, ‖ω‖ ≤ π).
/// Assumes a unit rotation.  Accuracy ~1e-15 (measured against mpmath's
/// expm in tests/core/test_screw.cpp).
/// @code
/// const exp_coords<double> xi = to_exp_coords(posed::from_translation(vec3d{1, 2, 3}));
/// for (double v : xi) std::cout << v << ' ';
/// std::cout << '\n';
/// // → 0 0 0 1 2 3
/// @endcode
template <class T> exp_coords<T> to_exp_coords(const pose<T>& p) noexcept {
  const dual_quaternion<T> l = log(from_pose(p));
  return {2 * l.real.x, 2 * l.real.y, 2 * l.real.z, 2 * l.dual.x, 2 * l.dual.y, 2 * l.dual.z};
}
/// The pose expm(τ(ξ)) (scipy's from_exp_coords).  Any finite ξ; the
/// rotation is unit to rounding.  NaN/inf propagate.
/// @code
/// // rotation vector first, then the linear part (scipy's as_exp_coords)
/// const posed p = from_exp_coords(exp_coords<double>{0, 0, 0, 1, 2, 3});
/// std::cout << format(p) << '\n';
/// // → {q: [1, (0, 0, 0)], t: (1, 2, 3)}
/// @endcode
template <class T> pose<T> from_exp_coords(const exp_coords<T>& xi) noexcept {
  const dual_quaternion<T> half{quaternion<T>::from_wxyz(0, xi[0] / 2, xi[1] / 2, xi[2] / 2),
                                quaternion<T>::from_wxyz(0, xi[3] / 2, xi[4] / 2, xi[5] / 2)};
  return to_pose(exp(half));
}
/// Checked `from_exp_coords`: errc::non_finite for a NaN or infinite coordinate.
/// @code
/// std::cout << to_string(try_from_exp_coords(exp_coords<double>{0, 0, 1e308 * 10, 0, 0, 0}).error().code) << '\n';
/// // → non_finite
/// @endcode
template <class T> result<pose<T>> try_from_exp_coords(const exp_coords<T>& xi) noexcept {
  for (T c : xi)
    if (!std::isfinite(c)) return error{errc::non_finite, "from_exp_coords: `xi` has a NaN or infinite component"};
  return from_exp_coords(xi);
}

/// The screw parameters of a pose (see the top of this header): θ ∈ [0, π].
/// Assumes a unit rotation.
/// @code
/// const posed p{from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0)), vec3d{0, 0, 2}};
/// const screw_motion<double> s = to_screw(p);
/// std::cout << s.direction.z << ' ' << degrees_from_radians(s.angle) << ' ' << s.displacement << '\n';
/// // → 1 90 2
/// @endcode
template <class T> screw_motion<T> to_screw(const pose<T>& p) noexcept {
  const exp_coords<T> xi = to_exp_coords(p);
  const vec3<T> w{xi[0], xi[1], xi[2]}, v{xi[3], xi[4], xi[5]};
  const T theta = norm(w);
  screw_motion<T> s;
  if (theta == 0) {
    const T d = norm(v);
    if (d > 0) {
      s.direction = v / d;
      s.displacement = d;
    }
    return s;
  }
  s.direction = w / theta;
  s.angle = theta;
  s.displacement = dot(s.direction, v);
  s.moment = (v - s.displacement * s.direction) / theta;
  return s;
}

/// The pose of a screw motion.  `direction` need only be non-zero (it is
/// normalized); only the part of `moment` perpendicular to it is used.
/// Precondition: direction ≠ 0.  Fallback: a zero direction gives the
/// identity (`try_from_screw` reports it).
/// @code
/// const posed p = from_screw(screw_motion<double>{vec3d{0, 0, 1}, vec3d{0, 0, 0}, radians_from_degrees(90.0), 2.0});
/// std::cout << format(p) << '\n';
/// // → {q: [0.7071067811865476, (0, 0, 0.7071067811865475)], t: (0, 0, 2)}
/// @endcode
template <class T> pose<T> from_screw(const screw_motion<T>& s) noexcept {
  const T n = norm(s.direction);
  if (!(n > 0)) return pose<T>::identity();
  const vec3<T> l = s.direction / n;
  const vec3<T> m = s.moment - dot(s.moment, l) * l;
  const vec3<T> w = s.angle * l, v = s.displacement * l + s.angle * m;
  return from_exp_coords(exp_coords<T>{w.x, w.y, w.z, v.x, v.y, v.z});
}
/// Checked `from_screw`: errc::zero_norm for a zero direction,
/// errc::non_finite for a NaN or infinite parameter.
/// @code
/// std::cout << to_string(try_from_screw(screw_motion<double>{vec3d{0, 0, 0}, vec3d{0, 0, 0}, 1.0, 0.0}).error().code) << '\n';
/// // → zero_norm
/// @endcode
template <class T> result<pose<T>> try_from_screw(const screw_motion<T>& s) noexcept {
  if (!is_finite(s.direction) || !is_finite(s.moment) || !std::isfinite(s.angle) || !std::isfinite(s.displacement))
    return error{errc::non_finite, "from_screw: a screw parameter is NaN or infinite"};
  if (!(norm(s.direction) > 0)) return error{errc::zero_norm, "from_screw: `direction` is the zero vector"};
  return from_screw(s);
}

/// Screw linear interpolation (Kavan et al. 2006): a σ(a⁻¹b)ᵗ — the rigid
/// motion t of the way from a (t = 0) to b (t = 1) along the one screw that
/// takes a to b, at constant angular and sliding speed, on the short side
/// (relative rotation ≤ π; `log`).  For dual quaternions a, b (unit).
/// t outside [0, 1] extrapolates along the same screw.
/// @code
/// // halfway along the screw: half the turn, half the slide
/// const posed a = posed::identity();
/// const posed b{from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0)), vec3d{0, 0, 2}};
/// const posed m = sclerp(a, b, 0.5);
/// std::cout << degrees_from_radians(angle(m.rotation)) << ' ' << m.translation.z << '\n';
/// // → 45 1
/// @endcode
template <class T> dual_quaternion<T> sclerp(const dual_quaternion<T>& a, const dual_quaternion<T>& b, T t) noexcept {
  return a * pow(quaternion_conjugate(a) * b, t);
}
/// ScLERP of poses: a * expm(t logm(a⁻¹ b)) as matrices.  For two pure
/// rotations it is slerp (shortest arc) with zero translation; for two
/// pure translations (or two poses with the same rotation) the rotation
/// stays and the translation is lerped.  Assumes unit rotations.
template <class T> pose<T> sclerp(const pose<T>& a, const pose<T>& b, T t) noexcept {
  return to_pose(sclerp(from_pose(a), from_pose(b), t));
}
/// Checked ScLERP of poses: errc::non_finite for NaN/inf in a, b or t;
/// errc::zero_norm for a zero rotation (the rotations are normalized first).
/// @code
/// std::cout << to_string(try_sclerp(posed::identity(), posed{quatd::zero(), vec3d{0, 0, 0}}, 0.5).error().code) << '\n';
/// // → zero_norm
/// @endcode
template <class T> result<pose<T>> try_sclerp(const pose<T>& a, const pose<T>& b, T t) noexcept {
  if (!std::isfinite(t)) return error{errc::non_finite, "sclerp: `t` is NaN or infinite"};
  const result<pose<T>> ua = try_make_pose(a.rotation, a.translation);
  if (!ua) return error{ua.error().code, ua.error().code == errc::zero_norm ? "sclerp: the rotation of `a` is zero" : "sclerp: `a` has a NaN or infinite component"};
  const result<pose<T>> ub = try_make_pose(b.rotation, b.translation);
  if (!ub) return error{ub.error().code, ub.error().code == errc::zero_norm ? "sclerp: the rotation of `b` is zero" : "sclerp: `b` has a NaN or infinite component"};
  const pose<T> r = sclerp(*ua, *ub, t);
  if (!is_finite(r)) return error{errc::non_finite, "sclerp: the result overflows"};
  return r;
}

}  // namespace quatkit
