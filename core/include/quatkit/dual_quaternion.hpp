// quatkit/dual_quaternion.hpp — dual quaternions σ = r + ε d (ε² = 0), the
// algebra behind rigid motions, screw interpolation and skinning blends.
//
// Conventions.  r and d are quaternions in quatkit's own (w, x, y, z)
// storage; the pose (q, t) of pose.hpp (x ↦ R x + t) is the unit dual
// quaternion
//
//     σ = q + ε ½ t q          (t the pure quaternion [0, t])
//
// as in gl-matrix's quat2, scipy's RigidTransform, GLM's tdualquat and
// Kavan et al. 2007.  The product follows the quaternions' order: σ_a σ_b
// applies σ_b first, and from_pose(a * b) = from_pose(a) * from_pose(b).
// σ and −σ are the same rigid motion.
//
// Flat orders (named, as from_wxyz / from_xyzw are for quaternions):
//   from_xyzw_xyzw [x, y, z, w, dx, dy, dz, dw]: gl-matrix quat2 and scipy
//                  RigidTransform.from_dual_quat / as_dual_quat (default,
//                  scalar_first=False: real part first, each part scalar last);
//   from_wxyz_wxyz [w, x, y, z, dw, dx, dy, dz]: scipy with scalar_first=True.
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include "algebra.hpp"
#include "exp_log.hpp"
#include "pose.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "rotate.hpp"
#include "rotation_vector.hpp"
#include "vec3.hpp"

namespace quatkit {

/// A dual number real + ε dual (ε² = 0): what the norm of a dual quaternion is.
template <class T>
struct dual_number {
  T real = 0, dual = 0;
  friend constexpr bool operator==(const dual_number& a, const dual_number& b) noexcept { return a.real == b.real && a.dual == b.dual; }
  friend constexpr bool operator!=(const dual_number& a, const dual_number& b) noexcept { return !(a == b); }
};

/// σ = real + ε dual.  Default: the identity 1 + ε 0.
template <class T>
struct dual_quaternion {
  static_assert(std::is_floating_point<T>::value, "quatkit::dual_quaternion<T> needs a floating-point T");
  using value_type = T;
  quaternion<T> real{};
  quaternion<T> dual = quaternion<T>::zero();

  /// The identity motion 1 + ε 0.
  /// @code
  /// std::cout << dualquatd::identity().real << ' ' << dualquatd::identity().dual << '\n';
  /// // → [1, (0, 0, 0)] [0, (0, 0, 0)]
  /// @endcode
  static constexpr dual_quaternion identity() noexcept { return {}; }
  /// σ = r + ε d from its two parts (no check: see `is_unit`).
  /// @code
  /// // a translation by (2, 0, 0): 1 + ε ½ t
  /// const dualquatd s = dualquatd::from_real_dual(quatd::identity(), quatd::pure(vec3d{1, 0, 0}));
  /// std::cout << format(to_pose(s)) << '\n';
  /// // → {q: [1, (0, 0, 0)], t: (2, 0, 0)}
  /// @endcode
  static constexpr dual_quaternion from_real_dual(const quaternion<T>& r, const quaternion<T>& d) noexcept { return {r, d}; }
  /// [x, y, z, w, dx, dy, dz, dw]: gl-matrix quat2, scipy's default dual_quat order.
  /// @code
  /// // a gl-matrix quat2: the identity rotation, translation (2, 0, 0)
  /// const dualquatd s = dualquatd::from_xyzw_xyzw({0, 0, 0, 1, 1, 0, 0, 0});
  /// std::cout << format(to_pose(s)) << '\n';
  /// // → {q: [1, (0, 0, 0)], t: (2, 0, 0)}
  /// @endcode
  static constexpr dual_quaternion from_xyzw_xyzw(const std::array<T, 8>& a) noexcept {
    return {quaternion<T>::from_xyzw(a[0], a[1], a[2], a[3]), quaternion<T>::from_xyzw(a[4], a[5], a[6], a[7])};
  }
  /// [w, x, y, z, dw, dx, dy, dz]: scipy's dual_quat with scalar_first=True.
  /// @code
  /// const dualquatd s = dualquatd::from_wxyz_wxyz({1, 0, 0, 0, 0, 0, 1.5, 0});
  /// std::cout << format(to_pose(s)) << '\n';
  /// // → {q: [1, (0, 0, 0)], t: (0, 3, 0)}
  /// @endcode
  static constexpr dual_quaternion from_wxyz_wxyz(const std::array<T, 8>& a) noexcept {
    return {quaternion<T>::from_wxyz(a[0], a[1], a[2], a[3]), quaternion<T>::from_wxyz(a[4], a[5], a[6], a[7])};
  }
  /// [x, y, z, w, dx, dy, dz, dw]: gl-matrix quat2, scipy's default dual_quat order.
  /// @code
  /// for (double v : from_pose(posed::from_translation(vec3d{2, 0, 0})).to_xyzw_xyzw()) std::cout << v << ' ';
  /// std::cout << '\n';
  /// // → 0 0 0 1 1 0 0 0
  /// @endcode
  constexpr std::array<T, 8> to_xyzw_xyzw() const noexcept { return {real.x, real.y, real.z, real.w, dual.x, dual.y, dual.z, dual.w}; }
  /// [w, x, y, z, dw, dx, dy, dz]: scipy's dual_quat with scalar_first=True.
  /// @code
  /// for (double v : from_pose(posed::from_translation(vec3d{2, 0, 0})).to_wxyz_wxyz()) std::cout << v << ' ';
  /// std::cout << '\n';
  /// // → 1 0 0 0 0 1 0 0
  /// @endcode
  constexpr std::array<T, 8> to_wxyz_wxyz() const noexcept { return {real.w, real.x, real.y, real.z, dual.w, dual.x, dual.y, dual.z}; }

  /// Exact, component-wise equality (σ and −σ differ here; see `same_motion`).
  friend constexpr bool operator==(const dual_quaternion& a, const dual_quaternion& b) noexcept { return a.real == b.real && a.dual == b.dual; }
  friend constexpr bool operator!=(const dual_quaternion& a, const dual_quaternion& b) noexcept { return !(a == b); }
};

using dualquatf = dual_quaternion<float>;
using dualquatd = dual_quaternion<double>;
static_assert(std::is_trivially_copyable<dualquatd>::value, "dual_quaternion must be trivially copyable");
static_assert(sizeof(dualquatf) == 8 * sizeof(float), "dual_quaternion must be eight packed scalars");

template <class T> bool is_finite(const dual_quaternion<T>& s) noexcept { return is_finite(s.real) && is_finite(s.dual); }

template <class T> constexpr dual_quaternion<T> operator+(const dual_quaternion<T>& a, const dual_quaternion<T>& b) noexcept {
  return {a.real + b.real, a.dual + b.dual};
}
template <class T> constexpr dual_quaternion<T> operator-(const dual_quaternion<T>& a, const dual_quaternion<T>& b) noexcept {
  return {a.real - b.real, a.dual - b.dual};
}
/// −σ: the same rigid motion as σ.
template <class T> constexpr dual_quaternion<T> operator-(const dual_quaternion<T>& a) noexcept { return {-a.real, -a.dual}; }
template <class T> constexpr dual_quaternion<T> operator*(T k, const dual_quaternion<T>& a) noexcept { return {k * a.real, k * a.dual}; }
template <class T> constexpr dual_quaternion<T> operator*(const dual_quaternion<T>& a, T k) noexcept { return k * a; }

/// (r_a + ε d_a)(r_b + ε d_b) = r_a r_b + ε (r_a d_b + d_a r_b).  As motions,
/// a * b applies b first, then a.
template <class T> constexpr dual_quaternion<T> operator*(const dual_quaternion<T>& a, const dual_quaternion<T>& b) noexcept {
  return {a.real * b.real, a.real * b.dual + a.dual * b.real};
}

/// The unit dual quaternion of the pose (q, t): q + ε ½ t q.
/// @code
/// const posed p{from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0)), vec3d{1, 2, 3}};
/// const dualquatd s = from_pose(p);
/// const vec3d x = transform_point(s, vec3d{1, 0, 0});
/// std::cout << x.x << ' ' << x.y << ' ' << x.z << ' ' << is_unit(s) << '\n';
/// // → 1 3 3 1
/// @endcode
template <class T> constexpr dual_quaternion<T> from_pose(const pose<T>& p) noexcept {
  return {p.rotation, T(0.5) * (quaternion<T>::pure(p.translation) * p.rotation)};
}
/// The pose of a unit dual quaternion: (r, 2 d r*).  Assumes σ unit (both
/// constraints); use `try_to_pose` for any σ with a non-zero real part.
/// @code
/// const posed p{from_axis_angle(vec3d{1, 0, 0}, 0.5), vec3d{1, 2, 3}};
/// std::cout << approx_equal(to_pose(from_pose(p)), p, 1e-12) << '\n';
/// // → 1
/// @endcode
template <class T> constexpr pose<T> to_pose(const dual_quaternion<T>& s) noexcept {
  const quaternion<T> t = s.dual * conjugate(s.real);
  return {s.real, {2 * t.x, 2 * t.y, 2 * t.z}};
}

/// Quaternion conjugate (r* + ε d*): the inverse of a unit σ, so
/// σ σ* = 1 and from_pose(inverse(p)) = quaternion_conjugate(from_pose(p)).
/// @code
/// // for a unit σ the inverse motion
/// const dualquatd s = from_pose(posed{from_axis_angle(vec3d{0, 0, 1}, 0.5), vec3d{1, 2, 3}});
/// std::cout << same_motion(s * quaternion_conjugate(s), dualquatd::identity(), 1e-12) << '\n';
/// // → 1
/// @endcode
template <class T> constexpr dual_quaternion<T> quaternion_conjugate(const dual_quaternion<T>& s) noexcept {
  return {conjugate(s.real), conjugate(s.dual)};
}
/// Dual-number conjugate (r − ε d).
/// @code
/// const dualquatd s = from_pose(posed::from_translation(vec3d{2, 0, 0}));
/// std::cout << format(to_pose(dual_conjugate(s))) << '\n';
/// // → {q: [1, (0, 0, 0)], t: (-2, 0, 0)}
/// @endcode
template <class T> constexpr dual_quaternion<T> dual_conjugate(const dual_quaternion<T>& s) noexcept { return {s.real, -s.dual}; }
/// Both conjugates (r* − ε d*): the one of the point sandwich
/// σ (1 + ε x) σ̄ = 1 + ε (R x + t).
/// @code
/// const dualquatd s = from_pose(posed::from_translation(vec3d{2, 0, 0}));
/// const dualquatd c = combined_conjugate(s);
/// std::cout << c.real << ' ' << c.dual << '\n';
/// // → [1, (-0, -0, -0)] [-0, (1, 0, 0)]
/// @endcode
template <class T> constexpr dual_quaternion<T> combined_conjugate(const dual_quaternion<T>& s) noexcept {
  return {conjugate(s.real), -conjugate(s.dual)};
}

/// σ σ* = ‖r‖² + ε 2 r·d, the squared norm, a dual number.
template <class T> constexpr dual_number<T> squared_norm(const dual_quaternion<T>& s) noexcept {
  return {squared_norm(s.real), 2 * dot(s.real, s.dual)};
}
/// ‖σ‖ = ‖r‖ + ε (r·d)/‖r‖ (the dual number whose square is squared_norm).
/// Precondition: r ≠ 0; fallback for r = 0: {0, 0}.
template <class T> dual_number<T> norm(const dual_quaternion<T>& s) noexcept {
  const T n = norm(s.real);
  if (!(n > 0)) return {n, is_finite(s.dual) ? T(0) : n * s.dual.w};
  return {n, dot(s.real, s.dual) / n};
}

/// True when ‖r‖ = 1 and r·d = 0 within tol (a unit dual quaternion, i.e. a
/// rigid motion).  r·d is compared relative to ‖r‖‖d‖ when d is large.
template <class T> bool is_unit(const dual_quaternion<T>& s, T tol = T(64) * std::numeric_limits<T>::epsilon()) noexcept {
  const T scale = std::fmax(T(1), norm(s.dual));
  return std::fabs(norm(s.real) - T(1)) <= tol && std::fabs(dot(s.real, s.dual)) <= tol * scale;
}

namespace detail {
template <class T> dual_quaternion<T> dq_normalized_nonzero(const dual_quaternion<T>& s, T n) noexcept {
  const quaternion<T> r = s.real / n, d = s.dual / n;
  // σ/‖σ‖ = (r + ε d)/(n + ε m) with m = r̂·d̂·n: the dual part loses its
  // component along r, which is both constraints at once (Kavan et al. 2007).
  return {r, d - dot(r, d) * r};
}
}  // namespace detail

/// σ / ‖σ‖: r/‖r‖ + ε (d/‖r‖ − r (r·d)/‖r‖³), unit with r·d = 0 — both
/// constraints.  For a unit σ it is σ to rounding; for a blend of unit dual
/// quaternions it is the rigid motion Kavan et al.'s DLB takes.  The motion's
/// translation 2 d r* is unchanged by the normalization.
/// Precondition: r ≠ 0.  Fallback: a zero real part gives the identity.
/// NaN/inf propagate (`try_normalized` reports them).
template <class T> dual_quaternion<T> normalized(const dual_quaternion<T>& s) noexcept {
  const T n = norm(s.real);
  if (!(n > 0) && is_finite(s)) return dual_quaternion<T>::identity();
  return detail::dq_normalized_nonzero(s, n);
}
/// Checked `normalized`: errc::non_finite for a NaN/inf component or a
/// result that overflows, errc::zero_norm for a zero real part.
template <class T> result<dual_quaternion<T>> try_normalized(const dual_quaternion<T>& s) noexcept {
  if (!is_finite(s)) return error{errc::non_finite, "dual_quaternion normalized: `s` has a NaN or infinite component"};
  const T n = norm(s.real);
  if (!(n > 0)) return error{errc::zero_norm, "dual_quaternion normalized: the real part of `s` is zero"};
  const dual_quaternion<T> u = detail::dq_normalized_nonzero(s, n);
  if (!is_finite(u)) return error{errc::non_finite, "dual_quaternion normalized: the result overflows (a dual part huge against a tiny real part)"};
  return u;
}

/// σ⁻¹ = r⁻¹ − ε r⁻¹ d r⁻¹, so σ σ⁻¹ = σ⁻¹ σ = 1, for any σ with r ≠ 0 (for a
/// unit σ this is the quaternion conjugate).  Fallback: r = 0 gives zero.
template <class T> dual_quaternion<T> inverse(const dual_quaternion<T>& s) noexcept {
  const quaternion<T> ri = inverse(s.real);
  return {ri, -(ri * s.dual * ri)};
}
/// Checked `inverse`: errc::zero_norm for a zero real part, errc::non_finite
/// for NaN/inf input or an overflowing result.
template <class T> result<dual_quaternion<T>> try_inverse(const dual_quaternion<T>& s) noexcept {
  if (!is_finite(s)) return error{errc::non_finite, "dual_quaternion inverse: `s` has a NaN or infinite component"};
  const result<quaternion<T>> ri = try_inverse(s.real);
  if (!ri) return error{ri.error().code, ri.error().code == errc::zero_norm ? "dual_quaternion inverse: the real part of `s` is zero"
                                                                            : "dual_quaternion inverse: the result overflows"};
  const dual_quaternion<T> out{*ri, -(*ri * s.dual * *ri)};
  if (!is_finite(out)) return error{errc::non_finite, "dual_quaternion inverse: the result overflows"};
  return out;
}

/// The pose of any σ with a non-zero real part (normalized first), checked:
/// errc::zero_norm for r = 0, errc::non_finite for NaN/inf.
/// @code
/// std::cout << to_string(try_to_pose(dualquatd::from_real_dual(quatd::zero(), quatd::zero())).error().code) << '\n';
/// // → zero_norm
/// @endcode
template <class T> result<pose<T>> try_to_pose(const dual_quaternion<T>& s) noexcept {
  const result<dual_quaternion<T>> u = try_normalized(s);
  if (!u) return u.error();
  return to_pose(*u);
}

/// The image of the point x under a unit σ: R x + t (through the pose).
template <class T> constexpr vec3<T> transform_point(const dual_quaternion<T>& s, const vec3<T>& x) noexcept {
  return transform_point(to_pose(s), x);
}

/// The same rigid motion within tol: σ ≈ τ or σ ≈ −τ, all eight components.
/// @code
/// const dualquatd s = from_pose(posed{from_axis_angle(vec3d{0, 1, 0}, 1.0), vec3d{1, 0, 0}});
/// std::cout << same_motion(s, -1.0 * s, 1e-12) << ' ' << (s == -1.0 * s) << '\n';
/// // → 1 0
/// @endcode
template <class T> bool same_motion(const dual_quaternion<T>& a, const dual_quaternion<T>& b, T tol) noexcept {
  return (approx_equal(a.real, b.real, tol) && approx_equal(a.dual, b.dual, tol)) ||
         (approx_equal(a.real, -b.real, tol) && approx_equal(a.dual, -b.dual, tol));
}

namespace detail {
/// c(θ) = (cos θ − sin θ/θ)/θ², the derivative term of the exponential; the
/// series −1/3 + θ²/30 − θ⁴/840 + θ⁶/45360 below θ = 1/8, where the quotient
/// cancels (its error ε/θ² meets the series' θ⁸/4·10⁶ there).
template <class T> T dq_exp_c(T theta) noexcept {
  const T t2 = theta * theta;
  if (theta < T(0.125)) return T(-1) / 3 + t2 * (T(1) / 30 + t2 * (T(-1) / 840 + t2 * (T(1) / 45360)));
  return (std::cos(theta) - std::sin(theta) / theta) / t2;
}
}  // namespace detail

/// The dual quaternion exponential exp(A + ε B) = exp(A) + ε Dexp_A(B), the
/// power series Σ (A + εB)ⁿ/n! (its ε part is the derivative of exp at A in
/// the direction B).  For A = [a₀, a], B = [b₀, b], θ = ‖a‖:
///
///     exp(A)      = e^a₀ [cos θ, sinc θ · a]
///     Dexp_A(B)   = e^a₀ (b₀ exp(A)/e^a₀ + [−(a·b) sinc θ, sinc θ · b + c(θ)(a·b) a])
///
/// with c(θ) = (cos θ − sinc θ)/θ².  exp(½ (ω + ε v)) is the rigid motion of
/// the twist (ω, v) (see screw.hpp); exp(0) is exactly the identity.
/// NaN/inf propagate.
template <class T> dual_quaternion<T> exp(const dual_quaternion<T>& s) noexcept {
  const vec3<T> a = s.real.vector(), b = s.dual.vector();
  const T theta = norm(a);
  const T sinc = detail::exp_log_sinc(theta), c = detail::dq_exp_c(theta);
  const T ab = dot(a, b);
  const T e = std::exp(s.real.w);
  const quaternion<T> r = quaternion<T>::from_scalar_vector(std::cos(theta), sinc * a);
  const quaternion<T> d = s.dual.w * r + quaternion<T>::from_scalar_vector(-ab * sinc, sinc * b + (c * ab) * a);
  return {e * r, e * d};
}
/// Checked `exp`: errc::non_finite for NaN/inf input or an overflowing result.
template <class T> result<dual_quaternion<T>> try_exp(const dual_quaternion<T>& s) noexcept {
  if (!is_finite(s)) return error{errc::non_finite, "dual_quaternion exp: `s` has a NaN or infinite component"};
  const dual_quaternion<T> r = exp(s);
  if (!is_finite(r)) return error{errc::non_finite, "dual_quaternion exp: the result overflows"};
  return r;
}

/// The logarithm of σ on the short side: of σ or −σ (the same rigid motion),
/// whichever has a real part with w ≥ 0, so exp(log σ) = ±σ, the rotation
/// part of log σ has angle ‖a‖ ≤ π/2 (a rotation of at most π), and
/// pow / ScLERP built on it take the shortest screw.  Any σ with r ≠ 0: the
/// dual norm n + ε m = ‖σ‖ contributes the scalar parts ln n + ε m/n, the
/// unit σ/‖σ‖ the pure parts a + ε b solving the exp formula above (a is
/// half the rotation vector, through `to_rotation_vector`).  At exactly
/// w = 0 (a half turn) the sign follows `canonical`'s tie-break.
/// Precondition: r ≠ 0.  Fallback: a zero real part gives log 1 = 0.
/// NaN/inf propagate (`try_log` reports them).
template <class T> dual_quaternion<T> log(const dual_quaternion<T>& s) noexcept {
  const T n = norm(s.real);
  if (!(n > 0) && is_finite(s)) return {quaternion<T>::zero(), quaternion<T>::zero()};
  dual_quaternion<T> u = detail::dq_normalized_nonzero(s, n);
  const T m = dot(s.real, s.dual) / n;  // dual part of ‖σ‖
  if (canonical(u.real) != u.real) u = -u;
  const vec3<T> a = T(0.5) * to_rotation_vector(u.real);
  const T theta = norm(a);
  const T sinc = detail::exp_log_sinc(theta), c = detail::dq_exp_c(theta);
  const T ab = -u.dual.w / sinc;
  const vec3<T> b = (u.dual.vector() - (c * ab) * a) / sinc;
  return {quaternion<T>::from_scalar_vector(std::log(n), a), quaternion<T>::from_scalar_vector(m / n, b)};
}
/// Checked `log`: errc::non_finite for NaN/inf input or an overflowing
/// result, errc::zero_norm for r = 0.
template <class T> result<dual_quaternion<T>> try_log(const dual_quaternion<T>& s) noexcept {
  if (!is_finite(s)) return error{errc::non_finite, "dual_quaternion log: `s` has a NaN or infinite component"};
  if (!(norm(s.real) > 0)) return error{errc::zero_norm, "dual_quaternion log: the real part of `s` is zero"};
  const dual_quaternion<T> l = log(s);
  if (!is_finite(l)) return error{errc::non_finite, "dual_quaternion log: the result overflows"};
  return l;
}

/// σᵗ = exp(t log σ) on the short side (see `log`): for a unit σ the screw
/// motion t of the way along σ's screw (angle tθ, displacement t·d about and
/// along the same axis).  pow(σ, 0) is exactly the identity; pow(σ, 1) = ±σ.
/// Precondition and fallback as `log`.
template <class T> dual_quaternion<T> pow(const dual_quaternion<T>& s, T t) noexcept { return exp(t * log(s)); }
/// Checked `pow`: errors of `try_log`, and errc::non_finite for a
/// non-finite t or an overflowing result.
template <class T> result<dual_quaternion<T>> try_pow(const dual_quaternion<T>& s, T t) noexcept {
  if (!std::isfinite(t)) return error{errc::non_finite, "dual_quaternion pow: `t` is NaN or infinite"};
  const result<dual_quaternion<T>> l = try_log(s);
  if (!l) return l.error();
  const dual_quaternion<T> r = exp(t * *l);
  if (!is_finite(r)) return error{errc::non_finite, "dual_quaternion pow: the result overflows"};
  return r;
}

}  // namespace quatkit
