// quatkit/rotation_spline.hpp — a C² curve of rotations through timed keys:
// continuous angular velocity AND angular acceleration, the method of scipy's
// `RotationSpline` (scipy/spatial/transform/_rotation_spline.py; N. Mayorov,
// "Smooth attitude interpolation", 2019), returning the rotation, the angular
// velocity and the angular acceleration at any time.
//
// On segment i (tᵢ ≤ t ≤ tᵢ₊₁, hᵢ = tᵢ₊₁ − tᵢ, τ = t − tᵢ) the rotation is
//   R(t) = qᵢ · exp(θ(τ)),   θ(τ) = c₃τ³ + c₂τ² + c₁τ  (a rotation vector),
// a cubic in the rotation vector relative to the segment's first key, with
// θ(hᵢ) = rᵢ = log(qᵢ⁻¹qᵢ₊₁) (shortest, ‖rᵢ‖ ≤ π), θ'(0) = ωᵢ and
// θ'(hᵢ) = A(rᵢ) ωᵢ₊₁, where ωᵢ is the angular velocity at key i and
// A(θ) = J_r(θ)⁻¹ maps it to the rotation vector's derivative:
//   c₁ = ωᵢ,  c₂ = (3rᵢ − 2hᵢωᵢ − hᵢ dᵢ)/hᵢ²,  c₃ = (−2rᵢ + hᵢωᵢ + hᵢ dᵢ)/hᵢ³,  dᵢ = A(rᵢ)ωᵢ₊₁.
// Angular velocity and acceleration, BODY frame (ω = R⁻¹Ṙ as a vector, what a
// gyroscope fixed to the rotating body measures; scipy's `spline(t, 1)` and
// `spline(t, 2)` are these — checked against scipy 1.10 in
// tests/core/test_rotation_spline.cpp; the world-frame values are R(t)·ω and
// R(t)·α, since d/dt(Rω) = Rω̇ + Ṙω = Rω̇):
//   ω(t) = J_r(θ) θ',   α(t) = J_r(θ) θ'' + n(θ, θ'),
//   J_r(θ) = I − (1 − cos‖θ‖)/‖θ‖² [θ]× + (‖θ‖ − sin‖θ‖)/‖θ‖³ [θ]×²  (the right Jacobian of exp),
// with n the quadratic term of d/dt J_r(θ(t)) θ' (scipy's
// `_angular_acceleration_nonlinear_term`).
//
// The key rates: ω₀ = r₀/h₀ and ω_{N−1} = r_{N−2}/h_{N−2} (each end's mean
// rate, scipy's end conditions); the interior ωᵢ make α continuous at every
// interior key — a block-tridiagonal system in the ωᵢ,
//   2J_r(rᵢ₋₁)ωᵢ₋₁/hᵢ₋₁ + 4(1/hᵢ₋₁ + 1/hᵢ)ωᵢ + 2A(rᵢ)ωᵢ₊₁/hᵢ = 6rᵢ₋₁/hᵢ₋₁² + 6rᵢ/hᵢ² − n(rᵢ₋₁, A(rᵢ₋₁)ωᵢ),
// nonlinear through n, solved as scipy does by fixed-point iteration on n
// with a block Thomas solve per iteration (the blocks are diagonally
// dominant: ‖J_r‖ ≤ 1, ‖A‖ ≤ π/2 for ‖r‖ ≤ π) — but iterated to
// convergence at rounding level (scipy stops at a relative change of 1e-9
// after at most 10 iterations).  With two keys the spline is the slerp.
//
// The coefficient functions of ‖θ‖ (in J_r, A and n) are evaluated by their
// Taylor series below ‖θ‖ = 1 and in closed form above, so they keep full
// precision where the closed forms cancel (scipy switches to two-term series
// only below 1e-4, and its series for one of them has a typo: θ²/12604 for
// θ²/1260 — harmless at that size).
//
// Storage: a `rotation_spline` is a view of the track's times and keys plus
// the caller's array of N key rates; fitting writes the rates, and the
// spline is evaluated from the three arrays (no other state, no copy).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "algebra.hpp"
#include "keyframe_track.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "rotation_vector.hpp"
#include "vec3.hpp"

namespace quatkit {

/// A fitted C² rotation spline: the track's times and keys and the body-frame
/// angular velocities `rates` at the keys (rad per unit of time), all count long.
template <class T>
struct rotation_spline {
  const T* times = nullptr;
  const quaternion<T>* keys = nullptr;
  const vec3<T>* rates = nullptr;
  std::size_t count = 0;
};

/// The state of a rotation curve at one time: its rotation and its angular
/// velocity and acceleration, both in the body frame.
template <class T>
struct rotation_motion {
  quaternion<T> rotation;
  vec3<T> angular_velocity;      ///< body frame, rad per unit of time
  vec3<T> angular_acceleration;  ///< body frame, rad per unit of time²
};

namespace detail {

/// Σ c[k] x^k by Horner (x = θ²).
template <class T, std::size_t N> T spline_series(const std::array<double, N>& c, T x) noexcept {
  T s = static_cast<T>(c[N - 1]);
  for (std::size_t k = N - 1; k-- > 0;) s = s * x + static_cast<T>(c[k]);
  return s;
}

/// The scalar functions of ‖θ‖ in J_r, A and n.  Series coefficients (in θ²)
/// generated exactly from the Taylor series of sin and cos; the closed
/// forms are used for ‖θ‖ ≥ 1, where their cancellation costs at most
/// ~60 ε relative (in k2).
template <class T> struct spline_kernels {
  T a;   ///< (1 − cos θ)/θ²
  T b;   ///< (θ − sin θ)/θ³
  T k;   ///< (1 − (θ/2)cot(θ/2))/θ²   (in A = J_r⁻¹)
  T k1;  ///< (2(1 − cos θ) − θ sin θ)/θ⁴
  T k2;  ///< (−2θ + 3 sin θ − θ cos θ)/θ⁵
};

template <class T> spline_kernels<T> spline_kernels_at(T theta) noexcept {
  if (theta < 1) {
    const T x = theta * theta;
    static constexpr std::array<double, 10> a{0.5, -0.041666666666666664, 0.001388888888888889, -2.48015873015873e-05,
                                              2.755731922398589e-07, -2.08767569878681e-09, 1.1470745597729725e-11,
                                              -4.779477332387385e-14, 1.5619206968586225e-16, -4.110317623312165e-19};
    static constexpr std::array<double, 10> b{0.16666666666666666, -0.008333333333333333, 0.0001984126984126984,
                                              -2.7557319223985893e-06, 2.505210838544172e-08, -1.6059043836821613e-10,
                                              7.647163731819816e-13, -2.8114572543455206e-15, 8.22063524662433e-18,
                                              -1.9572941063391263e-20};
    static constexpr std::array<double, 10> k{0.08333333333333333, 0.001388888888888889, 3.306878306878307e-05,
                                              8.267195767195768e-07, 2.08767569878681e-08, 5.284190138687493e-10,
                                              1.3382536530684679e-11, 3.3896802963225827e-13, 8.586062056277845e-15,
                                              2.174868698558062e-16};
    static constexpr std::array<double, 10> k1{0.08333333333333333, -0.005555555555555556, 0.00014880952380952382,
                                               -2.204585537918871e-06, 2.08767569878681e-08, -1.376489471727567e-10,
                                               6.691268265342339e-13, -2.499073114973796e-15, 7.398571721961897e-18,
                                               -1.7793582784901146e-20};
    static constexpr std::array<double, 10> k2{-0.016666666666666666, 0.0007936507936507937, -1.6534391534391536e-05,
                                               2.0041686708353376e-07, -1.6059043836821615e-09, 9.17659647818378e-12,
                                               -3.936040156083729e-14, 1.3153016394598927e-16, -3.523129391410427e-19,
                                               7.736340341261368e-22};
    return {spline_series(a, x), spline_series(b, x), spline_series(k, x), spline_series(k1, x), spline_series(k2, x)};
  }
  const T s = std::sin(theta), c = std::cos(theta), h = std::sin(theta / 2);
  const T t2 = theta * theta, t3 = t2 * theta;
  const T one_minus_cos = 2 * h * h;  // no cancellation
  return {one_minus_cos / t2, (theta - s) / t3, (1 - (theta / 2) * std::cos(theta / 2) / h) / t2,
          (2 * one_minus_cos - theta * s) / (t2 * t2), (-2 * theta + 3 * s - theta * c) / (t3 * t2)};
}

/// J_r(θ) v = v − a θ×v + b θ×(θ×v): rotation-vector rate → body angular velocity.
template <class T> vec3<T> spline_jr(const vec3<T>& theta, const spline_kernels<T>& f, const vec3<T>& v) noexcept {
  const vec3<T> c = cross(theta, v);
  return v - f.a * c + f.b * cross(theta, c);
}
/// A(θ) v = J_r(θ)⁻¹ v = v + ½ θ×v + k θ×(θ×v).
template <class T> vec3<T> spline_jr_inverse(const vec3<T>& theta, const spline_kernels<T>& f, const vec3<T>& v) noexcept {
  const vec3<T> c = cross(theta, v);
  return v + T(0.5) * c + f.k * cross(theta, c);
}
/// n(θ, θ'): the part of d/dt[J_r(θ)θ'] quadratic in θ'.
template <class T> vec3<T> spline_nonlinear(const vec3<T>& theta, const spline_kernels<T>& f, const vec3<T>& d) noexcept {
  const T dp = dot(theta, d);
  const vec3<T> cp = cross(theta, d);
  return dp * (f.k1 * cp + f.k2 * cross(theta, cp)) + f.b * cross(d, cp);
}
/// The 3×3 matrix of v ↦ J_r(θ)v (inverse = false) or A(θ)v (inverse = true).
template <class T> mat3<T> spline_matrix(const vec3<T>& theta, bool inverse) noexcept {
  const spline_kernels<T> f = spline_kernels_at(norm(theta));
  const vec3<T> e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  vec3<T> col[3];
  for (int j = 0; j < 3; ++j) col[j] = inverse ? spline_jr_inverse(theta, f, e[j]) : spline_jr(theta, f, e[j]);
  return mat3<T>::from_columns(col[0], col[1], col[2]);
}

/// Solves M X = B for 3×3 M and `cols` right-hand columns (Gaussian
/// elimination with partial pivoting), in place in B.
template <class T> void spline_solve3(mat3<T> m, vec3<T>* b, int cols) noexcept {
  T a[3][3];
  T r[3][4];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) a[i][j] = m.at(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
    for (int c = 0; c < cols; ++c) r[i][c] = i == 0 ? b[c].x : i == 1 ? b[c].y : b[c].z;
  }
  for (int p = 0; p < 3; ++p) {
    int best = p;
    for (int i = p + 1; i < 3; ++i)
      if (std::fabs(a[i][p]) > std::fabs(a[best][p])) best = i;
    if (best != p) {
      for (int j = 0; j < 3; ++j) std::swap(a[p][j], a[best][j]);
      for (int c = 0; c < cols; ++c) std::swap(r[p][c], r[best][c]);
    }
    for (int i = p + 1; i < 3; ++i) {
      const T f = a[i][p] / a[p][p];
      for (int j = p; j < 3; ++j) a[i][j] -= f * a[p][j];
      for (int c = 0; c < cols; ++c) r[i][c] -= f * r[p][c];
    }
  }
  for (int c = 0; c < cols; ++c) {
    T x[3];
    for (int i = 2; i >= 0; --i) {
      T s = r[i][c];
      for (int j = i + 1; j < 3; ++j) s -= a[i][j] * x[j];
      x[i] = s / a[i][i];
    }
    b[c] = {x[0], x[1], x[2]};
  }
}

/// The spline on segment i at t (τ = t − tᵢ may lie outside [0, hᵢ]).
template <class T> rotation_motion<T> spline_on_segment(const rotation_spline<T>& s, std::size_t i, T t) noexcept {
  const T h = s.times[i + 1] - s.times[i], tau = t - s.times[i];
  const quaternion<T> qi = normalized(s.keys[i]);
  const vec3<T> r = to_rotation_vector(conjugate(qi) * normalized(s.keys[i + 1]));
  const vec3<T> d = spline_jr_inverse(r, spline_kernels_at(norm(r)), s.rates[i + 1]);
  const vec3<T> w = s.rates[i];
  const vec3<T> c1 = w;
  const vec3<T> c2 = (T(3) * r - (T(2) * h) * w - h * d) / (h * h);
  const vec3<T> c3 = (T(-2) * r + h * w + h * d) / (h * h * h);
  const vec3<T> theta = ((tau * c3 + c2) * tau + c1) * tau;
  const vec3<T> dtheta = (T(3) * tau * c3 + T(2) * c2) * tau + c1;
  const vec3<T> ddtheta = T(6) * tau * c3 + T(2) * c2;
  const spline_kernels<T> f = spline_kernels_at(norm(theta));
  return {tau == 0 ? qi : normalized(qi * from_rotation_vector(theta)), spline_jr(theta, f, dtheta),
          spline_jr(theta, f, ddtheta) + spline_nonlinear(theta, f, dtheta)};
}

template <class T> mat3<T> spline_scaled(T k, mat3<T> m) noexcept {
  for (T& e : m.m) e *= k;
  return m;
}

template <class T> T spline_abs_max(const vec3<T>& v) noexcept {
  return std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z)));
}

}  // namespace detail

/// The most fixed-point iterations `fit_rotation_spline` takes.
constexpr int rotation_spline_max_iterations = 100;

/// Fits the C² spline through a track: writes the N body-frame key rates to
/// `rates` (N = track.count) and returns the spline over the track's arrays
/// and `rates`.  O(N) per iteration; the iteration stops when no rate moves
/// by more than 4ε(1 + |rate|), or after `rotation_spline_max_iterations`
/// (the fixed point converges linearly, fast for segments well below 180°
/// per key interval; huge per-segment turns may not converge: the checked
/// form reports it).  Allocates 12 scalars per key of scratch.
/// Precondition: a valid track (`try_make_keyframe_track`) and a `rates`
/// array of count elements.  Fallback: fewer than two keys write zero rates.
/// `iterations`, when not null, receives the number of iterations taken
/// (0 for two keys; rotation_spline_max_iterations + 1 if not converged).
/// @code
/// // keys at a constant rate of 1 rad/s about z: the fitted rates are that rate
/// const double times[3] = {0, 1, 2};
/// const quatd keys[3] = {quatd::identity(), from_axis_angle(vec3d{0, 0, 1}, 1.0), from_axis_angle(vec3d{0, 0, 1}, 2.0)};
/// vec3d rates[3];
/// const rotation_spline<double> s = fit_rotation_spline(try_make_keyframe_track(times, keys, 3).value(), rates);
/// std::cout << s.count << ' ' << rates[1].z << '\n';
/// // → 3 1
/// @endcode
template <class T> rotation_spline<T> fit_rotation_spline(const keyframe_track<T>& track, vec3<T>* rates, int* iterations = nullptr) {
  const std::size_t n = track.count;
  if (iterations != nullptr) *iterations = 0;
  if (n < 2) {
    for (std::size_t i = 0; i < n; ++i) rates[i] = {0, 0, 0};
    return {track.times, track.keys, rates, n};
  }
  std::vector<vec3<T>> r(n - 1);
  std::vector<T> h(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = track.times[i + 1] - track.times[i];
    r[i] = to_rotation_vector(conjugate(normalized(track.keys[i])) * normalized(track.keys[i + 1]));
  }
  rates[0] = r[0] / h[0];
  rates[n - 1] = r[n - 2] / h[n - 2];
  if (n == 2) return {track.times, track.keys, rates, n};
  for (std::size_t i = 1; i + 1 < n; ++i) rates[i] = r[i] / h[i];  // scipy's initial guess
  const std::size_t m = n - 2;                                     // unknowns: rates[1 .. n−2]
  std::vector<mat3<T>> jr(n - 1), jr_inv(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    jr[i] = detail::spline_matrix(r[i], false);
    jr_inv[i] = detail::spline_matrix(r[i], true);
  }
  std::vector<mat3<T>> upper(m);  // the eliminated super-diagonal blocks C'
  std::vector<vec3<T>> y(m);
  T previous_change = std::numeric_limits<T>::infinity();
  for (int it = 0; it < rotation_spline_max_iterations; ++it) {
    if (iterations != nullptr) *iterations = it + 1;
    // Row j (key i = j + 1): L x_{j−1} + D x_j + U x_{j+1} = b_j.
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t i = j + 1;
      const T diag = 4 * (1 / h[i - 1] + 1 / h[i]);
      const vec3<T> di = jr_inv[i - 1] * rates[i];
      vec3<T> b = (T(6) / (h[i - 1] * h[i - 1])) * r[i - 1] + (T(6) / (h[i] * h[i])) * r[i] -
                  detail::spline_nonlinear(r[i - 1], detail::spline_kernels_at(norm(r[i - 1])), di);
      if (j == 0) b = b - (T(2) / h[0]) * (jr[0] * rates[0]);
      if (j + 1 == m) b = b - (T(2) / h[n - 2]) * (jr_inv[n - 2] * rates[n - 1]);
      mat3<T> mm = mat3<T>::from_rows(diag, 0, 0, 0, diag, 0, 0, 0, diag);
      if (j > 0) {
        const mat3<T> l = detail::spline_scaled(T(2) / h[i - 1], jr[i - 1]);
        const mat3<T> lc = l * upper[j - 1];
        for (std::size_t e = 0; e < 9; ++e) mm.m[e] -= lc.m[e];
        b = b - l * y[j - 1];
      }
      vec3<T> rhs[4];
      const mat3<T> u = detail::spline_scaled(T(2) / h[i], jr_inv[i]);
      for (std::size_t c = 0; c < 3; ++c) rhs[c] = {u.at(0, c), u.at(1, c), u.at(2, c)};
      rhs[3] = b;
      detail::spline_solve3(mm, rhs, 4);
      upper[j] = mat3<T>::from_columns(rhs[0], rhs[1], rhs[2]);
      y[j] = rhs[3];
    }
    // Back substitution, and the largest change of a rate against the largest rate.
    T change = 0, size = 0;
    vec3<T> next = y[m - 1];
    for (std::size_t j = m; j-- > 0;) {
      if (j + 1 < m) next = y[j] - upper[j] * next;
      change = std::fmax(change, detail::spline_abs_max(next - rates[j + 1]));
      size = std::fmax(size, detail::spline_abs_max(next));
      rates[j + 1] = next;
    }
    // Converged at rounding level; or no longer improving once within √ε
    // (the last bits of a linear contraction can oscillate).
    const T eps = std::numeric_limits<T>::epsilon();
    if (!(change > 8 * eps * (1 + size))) return {track.times, track.keys, rates, n};
    if (change >= previous_change && change <= std::sqrt(eps) * (1 + size)) return {track.times, track.keys, rates, n};
    previous_change = change;
  }
  if (iterations != nullptr) *iterations = rotation_spline_max_iterations + 1;  // not converged
  return {track.times, track.keys, rates, n};
}

/// fit_rotation_spline, checked: errc::invalid_argument for a track of
/// fewer than two keys or a null `rates`, and when the fixed-point iteration
/// has not converged after `rotation_spline_max_iterations` (turns of nearly
/// 180° per segment with very unequal intervals), errc::non_finite when a
/// rate overflows (intervals of subnormal length).  The track's arrays were
/// checked by `try_make_keyframe_track`.
/// @code
/// const double times[2] = {0, 1};
/// const quatd keys[2] = {quatd::identity(), from_axis_angle(vec3d{1, 0, 0}, 0.5)};
/// vec3d rates[2];
/// const auto s = try_fit_rotation_spline(try_make_keyframe_track(times, keys, 2).value(), rates);
/// std::cout << s.has_value() << ' ' << rates[0].x << '\n';
/// // → 1 0.5
/// @endcode
template <class T> result<rotation_spline<T>> try_fit_rotation_spline(const keyframe_track<T>& track, vec3<T>* rates) {
  if (track.count < 2 || track.times == nullptr || track.keys == nullptr)
    return error{errc::invalid_argument, "rotation_spline: the track has fewer than two keys"};
  if (rates == nullptr) return error{errc::invalid_argument, "rotation_spline: `rates` is null"};
  int iterations = 0;
  const rotation_spline<T> s = fit_rotation_spline(track, rates, &iterations);
  for (std::size_t i = 0; i < track.count; ++i)
    if (!is_finite(rates[i])) return error{errc::non_finite, "rotation_spline: a key rate overflows (the key interval is too short)", i};
  if (iterations > rotation_spline_max_iterations)
    return error{errc::invalid_argument, "rotation_spline: the angular rates did not converge (turns of nearly 180 degrees per segment)"};
  return s;
}

/// The spline's rotation, body angular velocity and body angular
/// acceleration at time t.  Passes through every key exactly (at t = tᵢ the
/// rotation is normalized(keys[i]) bit for bit and the velocity is
/// rates[i]).  Outside [t₀, t_{N−1}]: `clamp` (default) holds the end key at
/// rest (zero velocity and acceleration); `extrapolate` continues the end
/// segment's cubic (scipy's behaviour).  O(log N).
/// Precondition: a fitted spline.  Fallbacks: count = 0 gives the identity at
/// rest, count = 1 the key at rest; an extrapolation so far that the cubic
/// overflows gives the nearer end key at rest.  A NaN t propagates.
/// @code
/// const double times[3] = {0, 1, 2};
/// const quatd keys[3] = {quatd::identity(), from_axis_angle(vec3d{0, 0, 1}, 1.0), from_axis_angle(vec3d{0, 0, 1}, 2.0)};
/// vec3d rates[3];
/// const rotation_spline<double> s = fit_rotation_spline(try_make_keyframe_track(times, keys, 3).value(), rates);
/// const rotation_motion<double> m = rotation_spline_at(s, 1.5);
/// std::cout << angle(m.rotation) << ' ' << m.angular_velocity.z << '\n';
/// // → 1.5 1
/// @endcode
template <class T>
rotation_motion<T> rotation_spline_at(const rotation_spline<T>& s, T t, out_of_range outside = out_of_range::clamp) noexcept {
  if (s.count == 0) return {quaternion<T>::identity(), {0, 0, 0}, {0, 0, 0}};
  if (s.count == 1) return {normalized(s.keys[0]), {0, 0, 0}, {0, 0, 0}};
  if (outside == out_of_range::clamp) {
    if (t < s.times[0]) return {normalized(s.keys[0]), {0, 0, 0}, {0, 0, 0}};
    if (t > s.times[s.count - 1]) return {normalized(s.keys[s.count - 1]), {0, 0, 0}, {0, 0, 0}};
  }
  const std::size_t i = detail::keyframe_segment_search(s.times, s.count, t);
  rotation_motion<T> m = detail::spline_on_segment(s, i, t);
  if (t == s.times[s.count - 1]) {  // the last key exactly, with its rate
    m.rotation = normalized(s.keys[s.count - 1]);
    m.angular_velocity = s.rates[s.count - 1];
  }
  // Extrapolated so far that the cubic overflows: the documented fallback is
  // the nearer end key at rest (what clamping gives).
  if ((!is_finite(m.rotation) || !is_finite(m.angular_velocity) || !is_finite(m.angular_acceleration)) && std::isfinite(t))
    return {normalized(s.keys[t < s.times[0] ? 0 : s.count - 1]), {0, 0, 0}, {0, 0, 0}};
  return m;
}

/// rotation_spline_at, checked: errc::invalid_argument for a spline of fewer
/// than two keys, errc::non_finite for a NaN/infinite t or an extrapolation
/// whose motion overflows.
/// @code
/// const double times[2] = {0, 1};
/// const quatd keys[2] = {quatd::identity(), from_axis_angle(vec3d{0, 0, 1}, 1.0)};
/// vec3d rates[2];
/// const rotation_spline<double> s = fit_rotation_spline(try_make_keyframe_track(times, keys, 2).value(), rates);
/// std::cout << to_string(try_rotation_spline_at(s, 1.0 / 0.0).error().code) << '\n';
/// // → non_finite
/// @endcode
template <class T>
result<rotation_motion<T>> try_rotation_spline_at(const rotation_spline<T>& s, T t,
                                                  out_of_range outside = out_of_range::clamp) noexcept {
  if (s.count < 2 || s.times == nullptr || s.keys == nullptr || s.rates == nullptr)
    return error{errc::invalid_argument, "rotation_spline_at: the spline has fewer than two keys"};
  if (!std::isfinite(t)) return error{errc::non_finite, "rotation_spline_at: `t` is NaN or infinite"};
  const rotation_motion<T> m = detail::spline_on_segment(s, detail::keyframe_segment_search(s.times, s.count, t), t);
  const bool inside = t >= s.times[0] && t <= s.times[s.count - 1];
  if ((inside || outside == out_of_range::extrapolate) &&
      (!is_finite(m.rotation) || !is_finite(m.angular_velocity) || !is_finite(m.angular_acceleration)))
    return error{errc::non_finite, "rotation_spline_at: the extrapolated motion overflows at `t`"};
  return rotation_spline_at(s, t, outside);
}

}  // namespace quatkit
