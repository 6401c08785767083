// quatkit/exp_log.hpp — the quaternion exponential, logarithm and real powers,
// for general quaternions (none of these functions assumes unit input).
//
// For q = [w, v] with θ = ‖v‖:
//   exp(q) = e^w [cos θ, (sin θ / θ) v]
//   log(q) = [ln ‖q‖, (atan2(θ, w) / θ) v]
//   pow(q, t) = exp(t · log q)
// On unit quaternions log and exp are the maps between rotations and half
// rotation vectors: log [cos(α/2), sin(α/2) u] = [0, (α/2) u] for α ∈ [0, 2π).
#pragma once

#include <cmath>
#include <limits>

#include "algebra.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "vec3.hpp"

namespace quatkit {
namespace detail {

/// 2^-(digits/4) ≈ ε^(1/4) (2^-13 for double, 2^-6 for float).  Below it the
/// series 1 − x²/6 + x⁴/120 (for sin x / x) and 1 − x²/3 + x⁴/5 (for
/// atan x / x) are exact to rounding: the first omitted terms are ≤ ε^(3/2).
template <class T> constexpr T exp_log_series_cutoff() noexcept {
  return T(1) / T(1ull << (std::numeric_limits<T>::digits / 4));
}

/// sin(x)/x for any x, with sinc(0) = 1: the series near 0 (no 0/0), the
/// quotient elsewhere (accurate to ~2 ulp, sin being accurate).
template <class T> T exp_log_sinc(T x) noexcept {
  if (std::fabs(x) < exp_log_series_cutoff<T>()) {
    const T x2 = x * x;
    return T(1) - (x2 / T(6)) * (T(1) - x2 / T(20));
  }
  return std::sin(x) / x;
}

template <class T> constexpr T exp_log_pi() noexcept { return T(3.14159265358979323846264338327950288L); }

}  // namespace detail

/// The quaternion exponential exp([w, v]) = e^w [cos θ, (sin θ / θ) v], θ = ‖v‖
/// (the power series Σ qⁿ/n!).  Any quaternion, unit or not; exp of a pure
/// quaternion [0, (α/2) u] with unit u is the rotation by α about u.
///
/// Algorithm: sin θ / θ by its Taylor series for θ < ε^(1/4), so small and
/// zero ‖v‖ are exact to rounding without dividing by ~0 (exp(0) is exactly
/// the identity); the direct quotient elsewhere.  Accuracy: a few ulp relative
/// to ‖exp q‖ (measured: see tests/core/test_exp_log.cpp).
///
/// Overflow: when e^w exceeds the largest finite value (w > ~88.7 in float,
/// ~709.8 in double) the non-zero components come out as ±infinity (e^w is
/// applied as e^(w/2)·e^(w/2), so a component that is representable stays
/// finite) and zero components stay exactly zero — never inf·0 = NaN.
/// Fallback: a vector part so long that ‖v‖ overflows has no meaningful
/// cos/sin; the result is then e^w·[1, 0].  NaN input propagates; +inf in w
/// is treated like overflow.  `try_exp` reports all of these.
/// @code
/// // exp of the pure quaternion (0, θ n̂) is the rotation by 2θ about n̂
/// const quatd q = exp(quatd::pure(vec3d{0, 0, radians_from_degrees(45.0)}));
/// std::cout << degrees_from_radians(angle(q)) << '\n';
/// // → 90
/// @endcode
template <class T> quaternion<T> exp(const quaternion<T>& q) noexcept {
  const vec3<T> v = q.vector();
  const T theta = norm(v);
  T c = 1, k = 0;  // cos θ and sin θ / θ
  if (!(std::isinf(theta) && is_finite(v))) {
    c = std::cos(theta);
    k = detail::exp_log_sinc(theta);
  }
  const vec3<T> u = k * v;  // |uᵢ| ≤ 1: scale by e^w last, so no spurious under/overflow
  const T e = std::exp(q.w);
  if (!std::isinf(e)) return {e * c, e * u.x, e * u.y, e * u.z};
  // e^w overflowed (or w = +inf): e^w·a = (e^(w/2)·a)·e^(w/2) keeps every
  // representable product finite, and a zero component stays zero.
  const T h = std::exp(q.w / 2);
  const auto big = [h](T a) noexcept { return a == 0 ? a : (h * a) * h; };
  return {big(c), big(u.x), big(u.y), big(u.z)};
}

/// exp(q), checked: errc::non_finite for a NaN/infinite component of q, and
/// also for a result that overflows (a component beyond the largest finite
/// value: the checked form promises a finite result); errc::invalid_argument
/// when ‖v‖ itself overflows (its cosine and sine are undefined).
/// @code
/// std::cout << try_exp(quatd{1000, 0, 0, 0}).has_value() << ' ' << try_exp(quatd{1, 0, 0, 0}).value() << '\n';
/// // → 0 [2.718281828459045, (0, 0, 0)]
/// @endcode
template <class T> result<quaternion<T>> try_exp(const quaternion<T>& q) noexcept {
  if (!is_finite(q)) return error{errc::non_finite, "exp: q has a NaN or infinite component"};
  if (std::isinf(norm(q.vector())))
    return error{errc::invalid_argument, "exp: the length of the vector part of q overflows, its cos and sin are undefined"};
  const quaternion<T> r = exp(q);
  if (!is_finite(r)) return error{errc::non_finite, "exp: the result overflows (the scalar part of q is too large)"};
  return r;
}

/// The principal quaternion logarithm log([w, v]) = [ln ‖q‖, (φ / θ) v] with
/// θ = ‖v‖ and φ = atan2(θ, w) ∈ [0, π] the angle between q and the real axis.
/// Any non-zero quaternion, unit or not; exp(log q) = q.  For a unit
/// q = [cos(α/2), sin(α/2) u], α ∈ [0, 2π), log q = [0, (α/2) u].
///
/// Algorithm: atan2, not acos, so the angle is accurate everywhere without
/// clamping; for w > 0 and θ ≤ ε^(1/4)·w the series φ/θ = (1/w)(1 − r²/3 + r⁴/5),
/// r = θ/w, which covers θ → 0 (including v = 0) without dividing by ~0.
/// ln ‖q‖ is std::log of the overflow-safe norm, so its error is absolute
/// (~1 ulp of 1) when ‖q‖ ≈ 1.
///
/// Negative real q (v = 0, w < 0): every unit pure quaternion u gives
/// exp([ln|w|, π u]) = q; the documented choice is u = i, log q = [ln|w|, (π, 0, 0)].
/// (A tiny v switches to its own direction: the logarithm is discontinuous there.)
/// Zero q: ln 0 = −∞.  Fallback: log(0) = [lowest(), 0, 0, 0], the finite value
/// nearest −∞, so exp(log 0) = 0 exactly and pow(0, t) = 0 for t > 0.  Use
/// `try_log` to detect it.  NaN/inf input propagates.
/// @code
/// std::cout << log(from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0))) << '\n';
/// // → [0, (0, 0, 0.7853981633974483)]
/// @endcode
template <class T> quaternion<T> log(const quaternion<T>& q) noexcept {
  const vec3<T> v = q.vector();
  const T n = norm(q);
  if (n == 0) return {std::numeric_limits<T>::lowest(), 0, 0, 0};
  if (!detail::square_sum_in_range(squared_norm(q)) && is_finite(q)) {
    // ‖q‖² out of the normal range: ln ‖q‖ = ln ‖2^−e q‖ + e ln 2, and the
    // angle and axis are those of 2^−e q (an exact scaling; the components
    // it takes below the normals are negligible next to the largest).
    // Found by tests/fuzz/fuzz_exp_log (‖q‖ past max: ln(inf) and v/inf = 0)
    // and tests/core/test_magnitudes.cpp (a subnormal q: ‖v‖ rounded to a
    // few bits, so the angle was off by 4 %).
    const int e = detail::binade_exponent(q);
    const quaternion<T> l = log(detail::times_pow2(q, -e));
    return {l.w + static_cast<T>(e) * T(0.693147180559945309417232121458176568L), l.x, l.y, l.z};
  }
  const T lw = std::log(n);
  const T theta = norm(v);
  if (q.w > 0 && theta <= detail::exp_log_series_cutoff<T>() * q.w) {
    // atan(r)/r = 1 − r²/3 + r⁴/5 − …; v/w is small, so no overflow for tiny w.
    const T r = theta / q.w, r2 = r * r;
    const T k = T(1) - (r2 / T(3)) * (T(1) - T(3) * r2 / T(5));
    return {lw, (v.x / q.w) * k, (v.y / q.w) * k, (v.z / q.w) * k};
  }
  if (theta == 0) return {lw, detail::exp_log_pi<T>(), 0, 0};  // negative real: the axis i
  const T phi = std::atan2(theta, q.w);
  if (theta < std::numeric_limits<T>::min()) {
    // A subnormal θ keeps only a few bits, and v/θ would carry that error into
    // the axis (|log q| past π): take the axis from v scaled by an exact power
    // of two.  Found by tests/fuzz/fuzz_exp_log.
    const int e = std::ilogb(std::fmax(std::fmax(std::fabs(v.x), std::fabs(v.y)), std::fabs(v.z)));
    const vec3<T> u{std::ldexp(v.x, -e), std::ldexp(v.y, -e), std::ldexp(v.z, -e)};
    const T nu = norm(u);
    return {lw, (u.x / nu) * phi, (u.y / nu) * phi, (u.z / nu) * phi};
  }
  return {lw, (v.x / theta) * phi, (v.y / theta) * phi, (v.z / theta) * phi};  // v/θ first: no overflow for tiny θ
}

/// log(q), checked: errc::non_finite for NaN/inf input, errc::zero_norm for
/// q = 0 (ln 0 = −∞).
/// @code
/// std::cout << to_string(try_log(quatd::zero()).error().code) << '\n';
/// // → zero_norm
/// @endcode
template <class T> result<quaternion<T>> try_log(const quaternion<T>& q) noexcept {
  if (!is_finite(q)) return error{errc::non_finite, "log: q has a NaN or infinite component"};
  if (norm(q) == 0) return error{errc::zero_norm, "log: q is the zero quaternion (ln 0 = -inf)"};
  return log(q);
}

/// The real power qᵗ = exp(t · log q), for any quaternion q and any real t
/// (principal branch, through `log`).  pow(q, 0) is exactly the identity (also
/// for q = 0) and pow(q, 1) is exactly q.  q and qᵗ commute, so
/// pow(q, a)·pow(q, b) = pow(q, a + b) and pow(q, ½)² = q.
///
/// Unit q = [cos(α/2), sin(α/2) u] with α ∈ [0, 2π) (α > π when w < 0): qᵗ is
/// the rotation by t·α about the same axis u, [cos(tα/2), sin(tα/2) u].  So
/// q and −q (the same rotation) have different fractional powers: −q takes
/// the other way round (angle 2π − α about −u).  Use `canonical` first for
/// the short way.
///
/// Accuracy: that of exp and log, plus the conditioning of log near the
/// negative real axis (α → 2π), where the axis direction is ill-determined.
/// Zero q: follows log's fallback: pow(0, t) = 0 for t > 0, [inf, 0, 0, 0]
/// for t < 0 (exp's overflow rule).  Fallback when |t|·angle overflows
/// (|t| > ~max/π): the rotation part is undefined and dropped, giving
/// ‖q‖ᵗ·[1, 0].  NaN/inf input propagates.
/// @code
/// // a third of a half turn
/// std::cout << degrees_from_radians(angle(pow(from_axis_angle(vec3d{1, 0, 0}, radians_from_degrees(180.0)), 1.0 / 3))) << '\n';
/// // → 60
/// @endcode
template <class T> quaternion<T> pow(const quaternion<T>& q, typename quaternion<T>::value_type t) noexcept {
  if (t == 0) return quaternion<T>::identity();
  if (t == 1) return q;
  const quaternion<T> l = log(q);
  quaternion<T> p = t * l;
  if (!is_finite(p.vector()) && is_finite(l.vector()) && std::isfinite(t)) p.x = p.y = p.z = 0;
  return exp(p);
}

/// pow(q, t), checked: errc::non_finite for NaN/inf in q or t and for a result
/// that overflows; errc::zero_norm for q = 0 (even with t = 0: the checked form
/// needs log q); errc::invalid_argument when t·angle overflows.
/// @code
/// std::cout << to_string(try_pow(quatd::zero(), 0.5).error().code) << '\n';
/// // → zero_norm
/// @endcode
template <class T> result<quaternion<T>> try_pow(const quaternion<T>& q, typename quaternion<T>::value_type t) noexcept {
  if (!is_finite(q)) return error{errc::non_finite, "pow: q has a NaN or infinite component"};
  if (!std::isfinite(t)) return error{errc::non_finite, "pow: the exponent t is NaN or infinite"};
  if (norm(q) == 0) return error{errc::zero_norm, "pow: q is the zero quaternion (pow is exp(t log q))"};
  if (t == 0) return quaternion<T>::identity();
  const quaternion<T> p = t * log(q);
  if (!is_finite(p.vector())) return error{errc::invalid_argument, "pow: t times the angle of q overflows"};
  const quaternion<T> r = exp(p);
  if (!is_finite(r)) return error{errc::non_finite, "pow: the result overflows"};
  return t == 1 ? q : r;
}

}  // namespace quatkit
