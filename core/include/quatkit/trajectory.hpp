// quatkit/trajectory.hpp — orientation trajectories: the angular velocity
// along sampled orientations, and the orientation from a time-varying
// angular velocity ω(t) by a fourth-order method on the rotation group.
//
// Conventions as in integrate.hpp: an orientation q maps body to world
// coordinates; q̇ = ½ q [0, ω_body] = ½ [0, ω_world] q, ω_world = rotate(q, ω_body).
#pragma once

#include <cmath>
#include <cstddef>

#include "algebra.hpp"
#include "integrate.hpp"
#include "keyframe_track.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "rotate.hpp"
#include "rotation_vector.hpp"
#include "vec3.hpp"

namespace quatkit {

/// The angular velocity at every sample of a sampled trajectory (a track of
/// times and orientations), by finite differences on the rotation group:
/// around sample i, f(τ) = log(qᵢ⁻¹ q(tᵢ + τ)) (the rotation vector relative
/// to qᵢ, in qᵢ's body axes) is a smooth curve with f(0) = 0 and
/// f'(0) = ω_body(tᵢ), and it is differentiated by the three-point formulas
/// (second order, for unequal spacing too):
///   interior:  ωᵢ = (h₋² f(h₊) − h₊² f(−h₋)) / (h₊ h₋ (h₊ + h₋)),  h₋ = tᵢ − tᵢ₋₁, h₊ = tᵢ₊₁ − tᵢ,
///   first:     ω₀ = (b² f(a) − a² f(b)) / (a b (b − a)),  a = t₁ − t₀, b = t₂ − t₀ (one-sided),
///   last:      the mirror image, one-sided backwards;
/// with two samples, both get the constant rate log(q₀⁻¹q₁)/(t₁ − t₀)
/// (first order).  Exact (to rounding) for rotation at a constant body rate.
/// world: ωᵢ is rotated into world axes, rotate(qᵢ, ω_body).  Signs of the
/// samples do not matter.  Each log is taken the short way, so samples one
/// and two apart must differ by less than 180° (sample fast enough).
/// Writes track.count vectors to `out`.  O(N).  Precondition: a valid track;
/// fallback: fewer than two samples give ω = 0.
/// @code
/// // orientation samples of a body spinning at 2 rad/s about its z
/// const double times[3] = {0, 0.5, 1};
/// const quatd keys[3] = {quatd::identity(), from_axis_angle(vec3d{0, 0, 1}, 1.0), from_axis_angle(vec3d{0, 0, 1}, 2.0)};
/// vec3d omega[3];
/// sampled_angular_velocities(try_make_keyframe_track(times, keys, 3).value(), velocity_frame::body, omega);
/// for (const vec3d& w : omega) std::cout << w.z << ' ';
/// std::cout << '\n';
/// // → 2 2 2
/// @endcode
template <class T> void sampled_angular_velocities(const keyframe_track<T>& track, velocity_frame frame, vec3<T>* out) noexcept {
  const std::size_t n = track.count;
  const T* t = track.times;
  const auto f = [&track](std::size_t i, std::size_t j) noexcept {
    return to_rotation_vector(conjugate(normalized(track.keys[i])) * normalized(track.keys[j]));
  };
  if (n < 2) {
    for (std::size_t i = 0; i < n; ++i) out[i] = {0, 0, 0};
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    vec3<T> w;
    if (n == 2) {
      w = i == 0 ? f(0, 1) / (t[1] - t[0]) : f(1, 0) / (t[0] - t[1]);
    } else if (i == 0 || i == n - 1) {
      const std::size_t near = i == 0 ? 1 : n - 2, far = i == 0 ? 2 : n - 3;
      const T a = t[near] - t[i], b = t[far] - t[i];  // both negative at the last sample: the same formula
      w = (b * b * f(i, near) - a * a * f(i, far)) / (a * b * (b - a));
    } else {
      const T hm = t[i] - t[i - 1], hp = t[i + 1] - t[i];
      w = (hm * hm * f(i, i + 1) - hp * hp * f(i, i - 1)) / (hp * hm * (hp + hm));
    }
    out[i] = frame == velocity_frame::body ? w : rotate(normalized(track.keys[i]), w);
  }
}

/// sampled_angular_velocities, checked: errc::invalid_argument for a track
/// of fewer than two samples or a null `out`, errc::non_finite when a rate
/// overflows (samples too close in time).  Returns the count written.
/// @code
/// const double times[2] = {0, 1};
/// const quatd keys[2] = {quatd::identity(), from_axis_angle(vec3d{1, 0, 0}, 0.5)};
/// vec3d omega[2];
/// std::cout << try_sampled_angular_velocities(try_make_keyframe_track(times, keys, 2).value(), velocity_frame::world, omega).value() << ' ' << omega[0].x << '\n';
/// // → 2 0.5
/// @endcode
template <class T>
result<std::size_t> try_sampled_angular_velocities(const keyframe_track<T>& track, velocity_frame frame, vec3<T>* out) noexcept {
  if (track.count < 2 || track.times == nullptr || track.keys == nullptr)
    return error{errc::invalid_argument, "sampled_angular_velocities: the track has fewer than two samples"};
  if (out == nullptr) return error{errc::invalid_argument, "sampled_angular_velocities: `out` is null"};
  sampled_angular_velocities(track, frame, out);
  for (std::size_t i = 0; i < track.count; ++i)
    if (!is_finite(out[i]))
      return error{errc::non_finite, "sampled_angular_velocities: a rate overflows (samples too close in time)", i};
  return track.count;
}

/// The Gauss–Legendre nodes of `magnus4_step`: ω is sampled at
/// t + c₁h and t + c₂h, c₁,₂ = ½ ∓ √3/6.
/// @code
/// std::cout << magnus4_node<double>(0) << ' ' << magnus4_node<double>(1) << '\n';
/// // → 0.211325 0.788675
/// @endcode
template <class T> constexpr T magnus4_node(int which) noexcept {
  return which == 0 ? T(0.5L - 0.288675134594812882254574390250978727L) : T(0.5L + 0.288675134594812882254574390250978727L);
}

/// One step of the fourth-order Magnus integrator (Iserles & Nørsett 1999;
/// Blanes, Casas, Oteo & Ros 2009, eq. (253)) for q̇ = ½ q ω_body (or
/// ½ ω_world q), given ω at the two Gauss nodes t + c₁h, t + c₂h of the step:
///   world: q ← exp(Ω) q, Ω = (h/2)(ω₁ + ω₂) + (√3/12) h² ω₂ × ω₁,
///   body:  q ← q exp(Ω), Ω = (h/2)(ω₁ + ω₂) + (√3/12) h² ω₁ × ω₂,
/// with exp the rotation-vector map (from_rotation_vector), so the result is
/// a rotation (renormalized, as integrate's steps) and the global error is
/// O(h⁴).  For a constant ω it is `integrate`, exact.  Negative h steps
/// backwards.  Same fallbacks as integrate (a zero q is the identity; an Ω
/// that overflows is no rotation).
/// @code
/// // one step of h = 1 s at a constant 1 rad/s about z: exact
/// const vec3d w{0, 0, 1};
/// std::cout << angle(magnus4_step(quatd::identity(), w, w, 1.0, velocity_frame::body)) << '\n';
/// // → 1
/// @endcode
template <class T>
quaternion<T> magnus4_step(const quaternion<T>& q, const vec3<T>& omega1, const vec3<T>& omega2, T h, velocity_frame frame) noexcept {
  const T k = T(0.144337567297406441127287195125489364L) * h * h;  // √3/12 · h²
  const vec3<T> mean = (h / 2) * (omega1 + omega2);
  vec3<T> omega = frame == velocity_frame::world ? mean + k * cross(omega2, omega1) : mean + k * cross(omega1, omega2);
  // Ω overflowing from finite input: no meaningful angle mod 2π; as integrate, no rotation.
  if (!is_finite(omega) && is_finite(omega1) && is_finite(omega2) && std::isfinite(h)) omega = {0, 0, 0};
  const quaternion<T> e = from_rotation_vector(omega);
  const quaternion<T> start = detail::integrate_start(q);
  return normalized(frame == velocity_frame::world ? e * start : start * e);
}

/// The orientation at t₁ of q̇ = ½ q ω(t) (body) or ½ ω(t) q (world) from
/// q(t₀) = q0, by `steps` fourth-order Magnus steps of h = (t₁ − t₀)/steps;
/// `omega` is any callable T → vec3<T> (rad/s in the given frame), evaluated
/// twice per step.  Global error O(h⁴): halving h divides it by ≈ 16
/// (tests/core/test_trajectory.cpp).  t₁ < t₀ integrates backwards.
/// Precondition: steps ≥ 1 (0 returns normalized(q0)), q0 ≠ 0.
/// @code
/// // ω(t) = (0, 0, 2t): the angle at t = 1 is ∫ 2t dt = 1
/// const quatd q = integrate_angular_velocity(quatd::identity(), [](double t) { return vec3d{0, 0, 2 * t}; }, 0.0, 1.0, 10, velocity_frame::world);
/// std::cout << angle(q) << '\n';
/// // → 1
/// @endcode
template <class T, class Omega>
quaternion<T> integrate_angular_velocity(const quaternion<T>& q0, Omega&& omega, T t0, T t1, std::size_t steps,
                                         velocity_frame frame) {
  quaternion<T> q = normalized(q0);
  if (steps == 0) return q;
  const T h = (t1 - t0) / static_cast<T>(steps);
  for (std::size_t s = 0; s < steps; ++s) {
    const T start = t0 + static_cast<T>(s) * h;  // not accumulated: no drift in t
    const vec3<T> w1 = omega(start + magnus4_node<T>(0) * h), w2 = omega(start + magnus4_node<T>(1) * h);
    q = magnus4_step(q, w1, w2, h, frame);
  }
  return q;
}

/// integrate_angular_velocity, checked: errc::non_finite for NaN/inf in q0,
/// t0, t1, a non-finite ω(t) returned by `omega`, or ω times the step
/// overflowing (error::position is the step); errc::zero_norm for q0 = 0;
/// errc::invalid_argument for steps = 0.
/// @code
/// const auto r = try_integrate_angular_velocity(quatd::identity(), [](double) { return vec3d{0, 0, 1}; }, 0.0, 1.0, 0, velocity_frame::body);
/// std::cout << to_string(r.error().code) << '\n';
/// // → invalid_argument
/// @endcode
template <class T, class Omega>
result<quaternion<T>> try_integrate_angular_velocity(const quaternion<T>& q0, Omega&& omega, T t0, T t1, std::size_t steps,
                                                     velocity_frame frame) {
  if (!is_finite(q0)) return error{errc::non_finite, "integrate_angular_velocity: `q0` has a NaN or infinite component"};
  if (q0.w == 0 && q0.x == 0 && q0.y == 0 && q0.z == 0)
    return error{errc::zero_norm, "integrate_angular_velocity: `q0` is the zero quaternion"};
  if (!std::isfinite(t0) || !std::isfinite(t1)) return error{errc::non_finite, "integrate_angular_velocity: `t0` or `t1` is NaN or infinite"};
  if (steps == 0) return error{errc::invalid_argument, "integrate_angular_velocity: `steps` is zero"};
  quaternion<T> q = normalized(q0);
  const T h = (t1 - t0) / static_cast<T>(steps);
  for (std::size_t s = 0; s < steps; ++s) {
    const T start = t0 + static_cast<T>(s) * h;
    const vec3<T> w1 = omega(start + magnus4_node<T>(0) * h), w2 = omega(start + magnus4_node<T>(1) * h);
    if (!is_finite(w1) || !is_finite(w2))
      return error{errc::non_finite, "integrate_angular_velocity: `omega` returned a NaN or infinite component", s};
    if (!is_finite((h / 2) * (w1 + w2)) || !is_finite((h * h) * cross(w1, w2)))
      return error{errc::non_finite, "integrate_angular_velocity: `omega` times the step overflows", s};
    q = magnus4_step(q, w1, w2, h, frame);
  }
  return q;
}

}  // namespace quatkit
