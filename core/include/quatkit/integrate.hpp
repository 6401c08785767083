// quatkit/integrate.hpp — integrating a constant angular velocity exactly,
// and its inverse (the constant angular velocity between two orientations).
//
// An orientation q maps body coordinates to world coordinates (active,
// v_world = q v_body q⁻¹).  Its kinematics are q̇ = ½ q [0, ω_body] =
// ½ [0, ω_world] q, with ω_world = rotate(q, ω_body).  For ω constant over
// the step the solution is exact: q(t + dt) = q · exp(½ [0, ω dt]) (body)
// or exp(½ [0, ω dt]) · q (world), with exp(½[0, r]) = from_rotation_vector(r).
// Unlike first-order Euler steps (q += ½ q ω dt) this has no truncation
// error and does not inflate the norm.
#pragma once

#include <cmath>

#include "algebra.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "rotation_vector.hpp"
#include "vec3.hpp"

namespace quatkit {

/// The frame an angular velocity ω is expressed in.
enum class velocity_frame {
  body,   ///< ω in the rotating body's own axes (what a gyroscope strapped to it measures)
  world,  ///< ω in the fixed world axes
};

namespace detail {
// ω·dt, or a zero vector when the product overflows (finite inputs only):
// an angle beyond the largest finite value has no meaningful residue mod 2π.
template <class T> vec3<T> integrate_step_vector(const vec3<T>& omega, T dt, bool& overflow) noexcept {
  const vec3<T> r = dt * omega;
  overflow = is_finite(omega) && std::isfinite(dt) && !is_finite(r);
  return overflow ? vec3<T>{0, 0, 0} : r;
}
// q itself when ‖q‖² is a normal number (or q = 0, whose fallback is the
// identity), else q/‖q‖: the product with the step would overflow (to NaN
// after normalizing) for q near the largest finite value, or lose bits for a
// subnormal q (found by tests/wasm/hostile.test.js).
template <class T> quaternion<T> integrate_start(const quaternion<T>& q) noexcept {
  const bool zero = q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0;
  return zero || std::isnormal(squared_norm(q)) ? q : normalized(q);
}
}  // namespace detail

/// Advances the orientation q by a constant angular velocity `omega_body`
/// (rad/s, in the body frame) over `dt` seconds, exactly:
/// q · from_rotation_vector(ω dt).  Negative dt integrates backwards.
/// The result is renormalized (one `normalized` per step) so rounding does
/// not accumulate into norm drift over millions of steps; hence any non-zero
/// q is accepted and the result is always unit (q/‖q‖ advanced).
/// Fallbacks (finite input): q = 0 gives the identity (as `normalized`);
/// an ω·dt that overflows is treated as no rotation.  NaN/inf propagate.
/// @code
/// // spinning at 90°/s about the body's own z for one second
/// const quatd q = integrate_body(quatd::identity(), vec3d{0, 0, radians_from_degrees(90.0)}, 1.0);
/// std::cout << format(q, notation::array_wxyz, 6) << '\n';
/// // → [0.707107, 0, 0, 0.707107]
/// @endcode
template <class T> quaternion<T> integrate_body(const quaternion<T>& q, const vec3<T>& omega_body, typename quaternion<T>::value_type dt) noexcept {
  bool overflow = false;
  const vec3<T> r = detail::integrate_step_vector(omega_body, dt, overflow);
  return normalized(detail::integrate_start(q) * from_rotation_vector(r));
}

/// Advances q by a constant angular velocity `omega_world` (rad/s, in the
/// world frame) over `dt`: from_rotation_vector(ω dt) · q, renormalized.
/// integrate_world(q, rotate(q, ω_b), dt) = integrate_body(q, ω_b, dt).
/// Same fallbacks as `integrate_body`.
/// @code
/// // tilted 90° about x, then spun about the world's z: not the body's z
/// const quatd tilted = from_axis_angle(vec3d{1, 0, 0}, radians_from_degrees(90.0));
/// const quatd q = integrate_world(tilted, vec3d{0, 0, radians_from_degrees(90.0)}, 1.0);
/// const vec3d up = rotate(q, vec3d{0, 1, 0});
/// std::cout << std::round(up.x) << ' ' << std::round(up.y) << ' ' << std::round(up.z) << '\n';
/// // → -0 0 1
/// @endcode
template <class T> quaternion<T> integrate_world(const quaternion<T>& q, const vec3<T>& omega_world, typename quaternion<T>::value_type dt) noexcept {
  bool overflow = false;
  const vec3<T> r = detail::integrate_step_vector(omega_world, dt, overflow);
  return normalized(from_rotation_vector(r) * detail::integrate_start(q));
}

/// Either of the two, by frame.
/// @code
/// const vec3d omega{0, 0, radians_from_degrees(90.0)};
/// std::cout << format(integrate(quatd::identity(), omega, 1.0, velocity_frame::world), notation::array_wxyz, 6) << '\n';
/// // → [0.707107, 0, 0, 0.707107]
/// @endcode
template <class T>
quaternion<T> integrate(const quaternion<T>& q, const vec3<T>& omega, typename quaternion<T>::value_type dt, velocity_frame frame) noexcept {
  return frame == velocity_frame::body ? integrate_body(q, omega, dt) : integrate_world(q, omega, dt);
}

/// Checked `integrate`: errc::non_finite for NaN/inf in q, ω or dt, or when
/// ω·dt overflows; errc::zero_norm for q = 0; errc::invalid_argument for a
/// `frame` outside the enum (the unchecked form treats it as world).
/// @code
/// std::cout << try_integrate(quatd::zero(), vec3d{0, 0, 1}, 1.0, velocity_frame::body).has_value() << '\n';
/// // → 0
/// @endcode
template <class T>
result<quaternion<T>> try_integrate(const quaternion<T>& q, const vec3<T>& omega, typename quaternion<T>::value_type dt, velocity_frame frame) noexcept {
  if (!is_finite(q)) return error{errc::non_finite, "integrate: `q` has a NaN or infinite component"};
  if (!is_finite(omega)) return error{errc::non_finite, "integrate: `omega` has a NaN or infinite component"};
  if (!std::isfinite(dt)) return error{errc::non_finite, "integrate: `dt` is NaN or infinite"};
  if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) return error{errc::zero_norm, "integrate: `q` is the zero quaternion"};
  if (!is_finite(dt * omega)) return error{errc::non_finite, "integrate: `omega` * `dt` overflows"};
  if (frame != velocity_frame::body && frame != velocity_frame::world)
    return error{errc::invalid_argument, "integrate: `frame` is not a velocity_frame value (body, world)"};
  return integrate(q, omega, dt, frame);
}

/// The constant angular velocity (rad/s) that takes q0 to q1 in `dt`
/// seconds along the shortest path (rotation angle ≤ π), expressed in the
/// given frame — the inverse of `integrate`:
///   body:  ω = to_rotation_vector(q0⁻¹ q1) / dt,
///   world: ω = to_rotation_vector(q1 q0⁻¹) / dt,
/// so integrate(q0, angular_velocity(q0, q1, dt, f), dt, f) is q1 up to sign.
/// The signs of q0 and q1 do not matter.  Any non-zero q0, q1: both are
/// normalized first (so huge or tiny norms cannot overflow the product) and
/// the conjugate serves as the inverse.  Accuracy: that of to_rotation_vector,
/// divided by dt.  Precondition: dt ≠ 0, q0, q1 ≠ 0.  Fallbacks (finite
/// input): dt = 0 gives ω = 0; a zero quaternion counts as the identity (as
/// in `normalized`); a subnormal dt may overflow ω to infinity.  NaN/inf propagate.
/// @code
/// const vec3d w = angular_velocity(quatd::identity(), from_axis_angle(vec3d{0, 0, 1}, 0.5), 0.25, velocity_frame::body);
/// std::cout << w.x << ' ' << w.y << ' ' << w.z << '\n';
/// // → 0 0 2
/// @endcode
template <class T>
vec3<T> angular_velocity(const quaternion<T>& q0, const quaternion<T>& q1, typename quaternion<T>::value_type dt, velocity_frame frame) noexcept {
  if (dt == 0) return {0, 0, 0};
  const quaternion<T> a = normalized(q0), b = normalized(q1);  // zero → identity: ω = 0 when both are zero
  const quaternion<T> delta = frame == velocity_frame::body ? conjugate(a) * b : b * conjugate(a);
  return to_rotation_vector(delta) / dt;
}

/// Checked `angular_velocity`: errc::non_finite for NaN/inf input,
/// errc::zero_norm for a zero q0 or q1, errc::invalid_argument for dt = 0 and
/// for a `frame` outside the enum (the unchecked form treats it as world).
/// @code
/// const quatd q = quatd::identity();
/// std::cout << to_string(try_angular_velocity(q, q, 0.0, velocity_frame::body).error().code) << '\n';
/// // → invalid_argument
/// @endcode
template <class T>
result<vec3<T>> try_angular_velocity(const quaternion<T>& q0, const quaternion<T>& q1, typename quaternion<T>::value_type dt, velocity_frame frame) noexcept {
  if (!is_finite(q0)) return error{errc::non_finite, "angular_velocity: `q0` has a NaN or infinite component"};
  if (!is_finite(q1)) return error{errc::non_finite, "angular_velocity: `q1` has a NaN or infinite component"};
  if (!std::isfinite(dt)) return error{errc::non_finite, "angular_velocity: `dt` is NaN or infinite"};
  if (q0.w == 0 && q0.x == 0 && q0.y == 0 && q0.z == 0)
    return error{errc::zero_norm, "angular_velocity: `q0` is the zero quaternion"};
  if (q1.w == 0 && q1.x == 0 && q1.y == 0 && q1.z == 0)
    return error{errc::zero_norm, "angular_velocity: `q1` is the zero quaternion"};
  if (dt == 0) return error{errc::invalid_argument, "angular_velocity: `dt` is zero"};
  if (frame != velocity_frame::body && frame != velocity_frame::world)
    return error{errc::invalid_argument, "angular_velocity: `frame` is not a velocity_frame value (body, world)"};
  const vec3<T> omega = angular_velocity(q0, q1, dt, frame);
  if (!is_finite(omega)) return error{errc::non_finite, "angular_velocity: the rotation / `dt` overflows"};
  return omega;
}

}  // namespace quatkit
