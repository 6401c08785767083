// quatkit/slerp.hpp — spherical and normalized linear interpolation of
// rotations (sheet, section 7, done robustly).
//
// The sheet's formula slerp(q₁, q₂, u) = sin((1−u)θ)/sin θ · q₁ + sin(uθ)/sin θ · q₂
// with cos θ = q₁·q₂ divides by a vanishing sin θ for equal or opposite inputs,
// loses accuracy through acos near θ = 0, and can take the long way round
// (q₂ and −q₂ are the same rotation, one of them more than 180° away).  Here:
//  - the arc is chosen explicitly (`arc`), shortest by default;
//  - θ = 2·atan2(‖a − b‖, ‖a + b‖) (Kahan, "How futile are mindless assessments
//    of roundoff in floating-point computation?", 2006): accurate for
//    every θ ∈ [0, π], no acos, no clamping;
//  - the interpolant is written about the midpoint of the arc,
//      q(t) = cos((t−½)θ) · (a+b)/‖a+b‖ + sin((t−½)θ) · (b−a)/‖b−a‖,
//    which equals the sheet's formula for unit a, b but never divides by sin θ;
//    the second coefficient is evaluated as (2t−1)·sinc((t−½)θ) / (‖(a+b, b−a)‖·sinc(θ/2))
//    when θ is tiny, so θ → 0 (and θ = 0 exactly) needs no division by ~0;
//  - the result is renormalized, so it is unit to ~1 ulp for every t.
#pragma once

#include <cmath>
#include <limits>

#include "algebra.hpp"
#include "exp_log.hpp"
#include "quaternion.hpp"
#include "result.hpp"

namespace quatkit {

/// Which of the two arcs from a to the rotation b to follow (b and −b are the
/// same rotation; in quaternion space one is at angle θ ≤ π/2 from a, the
/// other at π − θ).
enum class arc {
  shortest,  ///< use b or −b, whichever has dot(a, ·) ≥ 0: the rotation angle swept is ≤ π (default)
  longest,   ///< use b or −b, whichever has dot(a, ·) ≤ 0: the rotation angle swept is ≥ π (a → a is a full turn)
  as_given,  ///< use b as given, sign included (what the sheet's formula does)
};

namespace detail {

/// True for the three `arc` values (a value cast from another integer is
/// treated as `as_given` by the unchecked forms, and refused by the checked ones).
constexpr bool arc_valid(arc which) noexcept {
  return which == arc::shortest || which == arc::longest || which == arc::as_given;
}

template <class T> constexpr bool slerp_is_zero(const quaternion<T>& q) noexcept {
  return q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0;
}

/// b or −b per `which`, for the (normalized) start a.  dot = 0 exactly (both
/// arcs are π/2 in quaternion space) keeps b as given.
template <class T> quaternion<T> slerp_choose_arc(const quaternion<T>& a, const quaternion<T>& b, arc which) noexcept {
  const T d = dot(a, b);
  if ((which == arc::shortest && d < 0) || (which == arc::longest && d > 0)) return -b;
  return b;
}

/// The deterministic unit quaternion perpendicular to unit a used for exactly
/// antipodal endpoints: p = (−a.x, a.w, −a.z, a.y) in (w, x, y, z) order — the
/// component swap of Shoemake's slerp code, here equal to i·a, so the path
/// a → p → −a is a followed by a full turn about the fixed x axis:
/// q(t) = [cos πt, sin πt · (1, 0, 0)] · a.
template <class T> constexpr quaternion<T> slerp_perpendicular(const quaternion<T>& a) noexcept {
  return {-a.x, a.w, -a.z, a.y};
}

/// slerp for unit a, b with the arc already chosen; t ≠ 0, 1 not required.
template <class T> quaternion<T> slerp_unit(const quaternion<T>& a, const quaternion<T>& b, T t) noexcept {
  const quaternion<T> s = a + b, d = b - a;
  const T ns = norm(s), nd = norm(d);
  const T h = std::atan2(nd, ns);  // θ/2 ∈ [0, π/2]
  const T tc = 2 * t - 1;          // 2(t − ½): exact for t near ½ and for t = 0, 1
  const T phi = tc * h;            // (t − ½)θ
  // |t|·θ beyond the largest finite value: no position on the circle can be
  // computed (sin ±inf is NaN); the documented fallback is â, as at t = 0
  // (exact when θ = 0).  Found by tests/fuzz/fuzz_exp_log.
  if (!std::isfinite(phi) && std::isfinite(t) && std::isfinite(h)) return a;
  // (a+b)/‖a+b‖: for exactly antipodal a, b every great circle through them is
  // a geodesic; take the one through the documented perpendicular.
  // 1/‖a+b‖ overflows for a subnormal ‖a+b‖ (nearly antipodal ends): divide
  // there instead (found by tests/fuzz/fuzz_exp_log).
  const quaternion<T> m = ns >= std::numeric_limits<T>::min() ? s * (T(1) / ns)
                          : ns > 0                            ? s / ns
                                                              : slerp_perpendicular(a);
  // Coefficient of d = b − a: sin φ / ‖d‖, without dividing by ‖d‖ → 0.
  T kd;
  if (h >= exp_log_series_cutoff<T>()) {
    kd = std::sin(phi) / nd;
  } else {
    const T r = std::hypot(ns, nd);  // ‖a+b‖² + ‖a−b‖² = 4 for unit a, b
    kd = tc * exp_log_sinc(phi) / (r * exp_log_sinc(h));
  }
  return normalized(std::cos(phi) * m + kd * d);
}

template <class T> quaternion<T> nlerp_unit(const quaternion<T>& a, const quaternion<T>& b, T t) noexcept {
  // Extrapolating (|t| > 1), the weights 1 − t and t have opposite signs and
  // cancel: for b ≈ a and a huge t the sum even came out exactly 0, or
  // overflowed.  a + t(b − a) does not cancel, and halved it cannot overflow
  // for unit a, b (|(b − a)/2| ≤ 1).  Found by tests/fuzz/fuzz_exp_log.
  const quaternion<T> l = std::fabs(t) <= 1 ? (1 - t) * a + t * b : T(0.5) * a + t * (T(0.5) * (b - a));
  if (slerp_is_zero(l)) return slerp_perpendicular(a);  // b ≈ −a with rounding that cancels exactly: never NaN
  return normalized(l);
}

}  // namespace detail

/// Spherical linear interpolation (Shoemake, "Animating rotation with
/// quaternion curves", SIGGRAPH 1985) from a (t = 0) to b (t = 1) along the
/// great circle of the unit sphere S³, on the arc chosen by `which`.
///
/// Inputs need not be unit: a and b are normalized first, and the result is
/// always unit.  Constant angular speed: the quaternion-space angle from â to
/// slerp(t) is exactly t·θ (the rotation angle swept is 2tθ).
///
/// Endpoints: t = 0 returns normalized(a) bitwise; t = 1 returns the chosen
/// end bitwise: normalized(b) for as_given, and for shortest (longest)
/// normalized(b) when dot(a, b) ≥ 0 (≤ 0), otherwise −normalized(b), the same
/// rotation.  t outside [0, 1] extrapolates along the same great circle at the
/// same speed (slerp(a, b, 2) = b·(a⁻¹b) for unit a, b on the chosen arc).
///
/// Exactly antipodal ends under the chosen arc (b̂ = −â: as_given with b = −a,
/// or longest with b = ±a): the geodesic is not unique; the path goes through
/// the perpendicular p = (−a.x, a.w, −a.z, a.y) = i·â at t = ½, i.e.
/// slerp(t) = [cos πt, sin πt·(1, 0, 0)]·â, a full turn about the fixed x axis.
/// Nearly antipodal ends take their own (ill-conditioned but well-defined) circle.
///
/// Accuracy: a few ulp for t ∈ [0, 1] (measured in tests/core/test_slerp.cpp);
/// grows like |t − ½| for extrapolation.  Fallback when |t|·θ overflows
/// (|t| > ~max/π): the position on the circle is undefined and the result is
/// normalized(a), as at t = 0.  Precondition: a ≠ 0, b ≠ 0.
/// Fallback: a zero input is taken as the identity (`normalized`'s fallback).
/// NaN/inf input propagates; `try_slerp` reports it.
/// @code
/// const quatd a = quatd::identity();
/// const quatd b = from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0));
/// std::cout << degrees_from_radians(angle(slerp(a, b, 0.5))) << ' ' << degrees_from_radians(angle(slerp(a, b, 0.5, arc::longest))) << '\n';
/// // → 45 135
/// @endcode
template <class T>
quaternion<T> slerp(const quaternion<T>& a, const quaternion<T>& b, typename quaternion<T>::value_type t,
                    arc which = arc::shortest) noexcept {
  const quaternion<T> na = normalized(a);
  const quaternion<T> nb = detail::slerp_choose_arc(na, normalized(b), which);
  if (t == 0) return na;
  if (t == 1) return nb;
  return detail::slerp_unit(na, nb, t);
}

/// slerp(a, b, t, which), checked: errc::non_finite for a NaN/infinite
/// component of a or b or a non-finite t; errc::zero_norm for a zero a or b;
/// errc::invalid_argument for a `which` outside the enum.
/// @code
/// std::cout << to_string(try_slerp(quatd::identity(), quatd::zero(), 0.5).error().code) << '\n';
/// // → zero_norm
/// @endcode
template <class T>
result<quaternion<T>> try_slerp(const quaternion<T>& a, const quaternion<T>& b, typename quaternion<T>::value_type t,
                                arc which = arc::shortest) noexcept {
  if (!is_finite(a)) return error{errc::non_finite, "slerp: `a` has a NaN or infinite component"};
  if (!is_finite(b)) return error{errc::non_finite, "slerp: `b` has a NaN or infinite component"};
  if (!std::isfinite(t)) return error{errc::non_finite, "slerp: `t` is NaN or infinite"};
  if (detail::slerp_is_zero(a)) return error{errc::zero_norm, "slerp: `a` is the zero quaternion"};
  if (detail::slerp_is_zero(b)) return error{errc::zero_norm, "slerp: `b` is the zero quaternion"};
  if (!detail::arc_valid(which)) return error{errc::invalid_argument, "slerp: `which` is not an arc value (shortest, longest, as_given)"};
  return slerp(a, b, t, which);
}

/// Normalized linear interpolation: normalized((1 − t)·â + t·b̃), with b̃ = ±b̂
/// chosen by `which` exactly as in `slerp`.  Same endpoints as slerp (t = 0
/// gives normalized(a) bitwise, t = 1 the chosen end bitwise), same great
/// circle, same point at t = ½, unit result — but NOT constant angular speed:
/// the speed is sin θ / ‖(1−t)â + t b̃‖², fastest at t = ½, where it is
/// 1/cos²(θ/2) times the speed at the ends (4/3 for a 120° rotation, θ = π/3).
/// Cheaper than slerp (no trigonometry); t outside [0, 1] extrapolates along
/// the same circle, ever slower.
///
/// Exactly antipodal ends under the chosen arc (b̃ = −â): the straight chord
/// passes through 0 at t = ½.  Fallback: the path is made of two nlerps,
/// â → p for t < ½ and p → b̃ for t ≥ ½, through slerp's perpendicular
/// p = i·â, so it stays continuous and unit.  Zero inputs are taken as the
/// identity (use `try_nlerp`); NaN/inf propagates.  No unit-input assumption.
/// @code
/// const quatd b = from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0));
/// std::cout << format(nlerp(quatd::identity(), b, 0.25), notation::array_wxyz, 6) << '\n';
/// // → [0.98229, 0, 0, 0.187366]
/// @endcode
template <class T>
quaternion<T> nlerp(const quaternion<T>& a, const quaternion<T>& b, typename quaternion<T>::value_type t,
                    arc which = arc::shortest) noexcept {
  const quaternion<T> na = normalized(a);
  const quaternion<T> nb = detail::slerp_choose_arc(na, normalized(b), which);
  if (t == 0) return na;
  if (t == 1) return nb;
  if (detail::slerp_is_zero(na + nb)) {
    const quaternion<T> p = detail::slerp_perpendicular(na);
    // 2t (2t − 1) overflows for |t| > max/2; there t gives the same direction
    // (the start's share is 1/|t|, below ε).  Found by tests/fuzz/fuzz_exp_log.
    const T s = t < T(0.5) ? 2 * t : 2 * t - 1;
    const T u = std::isfinite(s) ? s : t;
    return t < T(0.5) ? detail::nlerp_unit(na, p, u) : detail::nlerp_unit(p, nb, u);
  }
  return detail::nlerp_unit(na, nb, t);
}

/// nlerp(a, b, t, which), checked: errors as `try_slerp` (the same checks, named nlerp).
/// @code
/// std::cout << try_nlerp(quatd::identity(), quatd{0, 0, 0, 1}, 0.5).has_value() << '\n';
/// // → 1
/// @endcode
template <class T>
result<quaternion<T>> try_nlerp(const quaternion<T>& a, const quaternion<T>& b, typename quaternion<T>::value_type t,
                                arc which = arc::shortest) noexcept {
  if (!is_finite(a)) return error{errc::non_finite, "nlerp: `a` has a NaN or infinite component"};
  if (!is_finite(b)) return error{errc::non_finite, "nlerp: `b` has a NaN or infinite component"};
  if (!std::isfinite(t)) return error{errc::non_finite, "nlerp: `t` is NaN or infinite"};
  if (detail::slerp_is_zero(a)) return error{errc::zero_norm, "nlerp: `a` is the zero quaternion"};
  if (detail::slerp_is_zero(b)) return error{errc::zero_norm, "nlerp: `b` is the zero quaternion"};
  if (!detail::arc_valid(which)) return error{errc::invalid_argument, "nlerp: `which` is not an arc value (shortest, longest, as_given)"};
  return nlerp(a, b, t, which);
}

}  // namespace quatkit
