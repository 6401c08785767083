// quatkit/squad_track.hpp — squad through timed keys: a C¹ curve of rotations
// (continuous angular velocity in time, for any key spacing), the cheap
// alternative to the C² `rotation_spline`.
//
// `squad_keys` (squad.hpp) uses one parameter u ∈ [0, 1] per segment, so with
// unequal key intervals the angular velocity dq/dt = (dq/du)/hᵢ jumps at the
// keys.  Here each key i gets a body-frame "half angular velocity" Wᵢ (the
// pure quaternion q⁻¹ dq/dt, ½ω), and each segment its own control points,
// chosen so that both segments meeting at key i leave and arrive with
// dq/dt = qᵢ Wᵢ.  With Lᵢ = log(qᵢ⁻¹qᵢ₊₁) and hᵢ = tᵢ₊₁ − tᵢ (squad's
// derivatives: dq/du = q₁(L + 2 log(q₁⁻¹s₁)) at u = 0, q₂(L − 2 log(q₂⁻¹s₂)) at u = 1):
//   sᵢ⁺ = qᵢ exp((hᵢ Wᵢ − Lᵢ)/2)        (segment i, at its start)
//   sᵢ⁻ = qᵢ exp((Lᵢ₋₁ − hᵢ₋₁ Wᵢ)/2)    (segment i − 1, at its end)
//   Wᵢ = (hᵢ mᵢ₋₁ + hᵢ₋₁ mᵢ)/(hᵢ₋₁ + hᵢ),  mⱼ = Lⱼ/hⱼ  (the three-point derivative, exact for quadratics)
//   W₀ = m₀/2, W_{N−1} = m_{N−2}/2          (Shoemake's end condition: the end key duplicated)
// evaluated as hᵢWᵢ and hᵢ₋₁Wᵢ through the interval ratio (no overflow for
// any intervals that are themselves finite; see squad_track_tangents).
// For equal intervals sᵢ⁺ = sᵢ⁻ = Shoemake's qᵢ exp(−(Lᵢ + log(qᵢ⁻¹qᵢ₋₁))/4), so
// the curve is `squad_keys` (to rounding).
#pragma once

#include <cmath>
#include <cstddef>

#include "algebra.hpp"
#include "exp_log.hpp"
#include "keyframe_track.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "squad.hpp"

namespace quatkit {

namespace detail {

/// The tangents at an interior key, each scaled to the segment it starts or
/// ends: h_next·W and h_prev·W (log units), with ρ = h_next/h_prev:
///   h_next·W = ρ²/(1+ρ) L_prev + 1/(1+ρ) L_next,   h_prev·W = ρ/(1+ρ) L_prev + 1/(ρ(1+ρ)) L_next.
/// Interval ratios beyond the floating-point range (ρ or 1/ρ overflowing)
/// take squad_keys' tangent (L_prev + L_next)/2 instead: finite, not C¹ there.
template <class T> void squad_track_tangents(const vec3<T>& l_prev, T h_prev, const vec3<T>& l_next, T h_next, vec3<T>& for_next,
                                             vec3<T>& for_prev) noexcept {
  const T rho = h_next / h_prev, inv = T(1) / (1 + rho);
  for_next = (rho * rho * inv) * l_prev + inv * l_next;
  for_prev = (rho * inv) * l_prev + (inv / rho) * l_next;
  const vec3<T> uniform = T(0.5) * (l_prev + l_next);
  if (!is_finite(for_next)) for_next = uniform;
  if (!is_finite(for_prev)) for_prev = uniform;
}

}  // namespace detail

/// The C¹ squad curve of a track at time t (see the top of this file).
/// Passes through every key (to rounding; the key's own value at t = tᵢ
/// exactly); the body angular velocity at key i is 2Wᵢ from both sides.
/// The keys' signs do not matter (each neighbour is aligned to its
/// predecessor, as in squad_keys).  Outside [t₀, t_{N−1}]: `clamp` (default)
/// holds the end key; `extrapolate` continues the end segment's squad.
/// O(log N).  Precondition: a valid track.  Fallbacks: count = 0 gives the
/// identity, count = 1 the key; an extrapolation so far that (t − tᵢ)/hᵢ
/// overflows gives the nearer end key.  A NaN t propagates.
/// @code
/// // C¹ through the keys: at a key it is the key
/// const double times[3] = {0, 1, 2};
/// const quatd keys[3] = {quatd::identity(), from_axis_angle(vec3d{0, 0, 1}, 1.0), from_axis_angle(vec3d{1, 0, 0}, 1.0)};
/// const keyframe_track<double> track = try_make_keyframe_track(times, keys, 3).value();
/// std::cout << same_rotation(squad_track_at(track, 1.0), keys[1], 1e-12) << '\n';
/// // → 1
/// @endcode
template <class T>
quaternion<T> squad_track_at(const keyframe_track<T>& track, T t, out_of_range outside = out_of_range::clamp) noexcept {
  const std::size_t n = track.count;
  if (n == 0) return quaternion<T>::identity();
  if (n == 1) return normalized(track.keys[0]);
  if (outside == out_of_range::clamp) {
    if (t <= track.times[0]) return normalized(track.keys[0]);
    if (t >= track.times[n - 1]) return normalized(track.keys[n - 1]);
  }
  const std::size_t i = detail::keyframe_segment_search(track.times, n, t);
  if (t == track.times[i]) return normalized(track.keys[i]);
  const T* ts = track.times;
  const quaternion<T> k1 = normalized(track.keys[i]);
  const quaternion<T> k2 = detail::squad_align(k1, normalized(track.keys[i + 1]));
  const quaternion<T> k0 = i > 0 ? detail::squad_align(k1, normalized(track.keys[i - 1])) : k1;
  const quaternion<T> k3 = i + 2 < n ? detail::squad_align(k2, normalized(track.keys[i + 2])) : k2;
  const auto log_of = [](const quaternion<T>& a, const quaternion<T>& b) noexcept { return log(conjugate(a) * b).vector(); };
  const vec3<T> l1 = log_of(k1, k2);  // segment i
  const T h1 = ts[i + 1] - ts[i];
  vec3<T> l0{}, l2{};
  T h0 = 0, h2 = 0;
  if (i > 0) l0 = log_of(k0, k1), h0 = ts[i] - ts[i - 1];
  if (i + 2 < n) l2 = log_of(k2, k3), h2 = ts[i + 2] - ts[i + 1];
  // v1: h1·W at key i (segment i's start), v2: h1·W at key i + 1 (its end); ends: the duplicated end key
  vec3<T> v1 = T(0.5) * l1, v2 = T(0.5) * l1, unused;
  if (i > 0) detail::squad_track_tangents(l0, h0, l1, h1, v1, unused);
  if (i + 2 < n) detail::squad_track_tangents(l1, h1, l2, h2, unused, v2);
  const quaternion<T> s1 = k1 * exp(quaternion<T>::pure(T(0.5) * (v1 - l1)));
  const quaternion<T> s2 = k2 * exp(quaternion<T>::pure(T(0.5) * (l1 - v2)));
  const T u = (t - ts[i]) / h1;
  if (!std::isfinite(u) && std::isfinite(t)) return normalized(track.keys[t < ts[0] ? 0 : n - 1]);  // as keyframe_at
  return squad(k1, k2, s1, s2, u);
}

/// squad_track_at, checked: errc::invalid_argument for a track of fewer than
/// two keys, errc::non_finite for a NaN/infinite t.
/// @code
/// const double times[2] = {0, 1};
/// const quatd keys[2] = {quatd::identity(), from_axis_angle(vec3d{0, 0, 1}, 1.0)};
/// const keyframe_track<double> track = try_make_keyframe_track(times, keys, 2).value();
/// std::cout << angle(try_squad_track_at(track, 0.5).value()) << '\n';
/// // → 0.5
/// @endcode
template <class T>
result<quaternion<T>> try_squad_track_at(const keyframe_track<T>& track, T t, out_of_range outside = out_of_range::clamp) noexcept {
  if (track.count < 2 || track.times == nullptr || track.keys == nullptr)
    return error{errc::invalid_argument, "squad_track_at: the track has fewer than two keys"};
  if (!std::isfinite(t)) return error{errc::non_finite, "squad_track_at: `t` is NaN or infinite"};
  return squad_track_at(track, t, outside);
}

}  // namespace quatkit
