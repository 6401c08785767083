// quatkit/from_matrix.hpp — rotation matrix → quaternion: the inverse of
// to_matrix.hpp (sheet, section 6, read backwards), plus the quaternion of the
// nearest rotation for matrices that are not quite orthogonal.
//
// Conventions as everywhere: active rotations of column vectors, matrices
// stored column-major and indexed through at(row, col); the quaternion q
// returned satisfies to_mat3(q) = M for a rotation matrix M, and is in
// canonical form (w ≥ 0, see `canonical`).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "algebra.hpp"
#include "detail/symmetric_eigen4.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "result.hpp"

namespace quatkit {

namespace detail {

/// Default tolerance of try_from_mat3: √ε (3.5e-4 for float, 1.5e-8 for
/// double).  Accepts matrices that went through long chains of arithmetic or
/// were stored with about 9 (double) or 4 (float) significant digits; rejects
/// anything visibly scaled, sheared or reflected.
template <class T> T from_matrix_default_tolerance() noexcept { return std::sqrt(std::numeric_limits<T>::epsilon()); }

/// Davenport's symmetric K(M), scalar first, for which qᵀ K q = tr(R(q)ᵀ M)
/// = Σᵢⱼ R(q)ᵢⱼ Mᵢⱼ for every unit q, R(q) = to_mat3(q).  Derivation: for unit q,
/// R = (w² − v·v) I + 2 v vᵀ + 2w [v]×, so tr(RᵀM) = (w² − v·v) tr M
/// + 2 vᵀ S v + 2w a·v with S = (M + Mᵀ)/2 and a = (M₂₁−M₁₂, M₀₂−M₂₀, M₁₀−M₀₁):
///
///     K = | tr M   aᵀ             |
///         | a      2S − (tr M) I  |
///
/// For M = R(q₀), K = 4 q₀q₀ᵀ − I, whose columns (plus I) are the four
/// candidates of Shepperd's method.  Bar-Itzhack's (2000) K₃ is this K / 3;
/// Davenport's K for B = M (Wahba's problem, align.hpp) is this K.  Row-major.
template <class W> std::array<W, 16> davenport_k(const mat3<W>& m) noexcept {
  const W m00 = m.at(0, 0), m01 = m.at(0, 1), m02 = m.at(0, 2);
  const W m10 = m.at(1, 0), m11 = m.at(1, 1), m12 = m.at(1, 2);
  const W m20 = m.at(2, 0), m21 = m.at(2, 1), m22 = m.at(2, 2);
  const W tr = m00 + m11 + m22;
  const W ax = m21 - m12, ay = m02 - m20, az = m10 - m01;
  const W sxy = m01 + m10, sxz = m02 + m20, syz = m12 + m21;
  return {tr, ax, ay, az,                         //
          ax, m00 - m11 - m22, sxy, sxz,          //
          ay, sxy, m11 - m00 - m22, syz,          //
          az, sxz, syz, m22 - m00 - m11};
}

/// The unit quaternion maximizing tr(R(q)ᵀ M) — the rotation nearest to M in
/// the Frobenius norm — as the top eigenvector of davenport_k(M), solved in
/// eigen4_work_t<T>.  Not canonicalized.  Also returns the eigenvalues of
/// K(2^−e M), where 2^e is M's largest entry rounded down to a power of two.
template <class T> symmetric_eigen4_result<eigen4_work_t<T>> nearest_rotation_eigen(const mat3<T>& m) noexcept {
  using W = eigen4_work_t<T>;
  mat3<W> mw;
  W big = 0;
  for (std::size_t i = 0; i < 9; ++i) {
    mw.m[i] = static_cast<W>(m.m[i]);
    big = std::fmax(big, std::fabs(mw.m[i]));
  }
  // K's entries are sums of three entries of M, which overflow for entries
  // near the largest finite value; K(cM) = cK(M) has the same eigenvectors,
  // so scale by an exact power of two first (found by tests/fuzz/fuzz_from_matrix).
  if (big != 0 && std::isfinite(big)) {
    const int e = std::ilogb(big);
    for (std::size_t i = 0; i < 9; ++i) mw.m[i] = std::ldexp(mw.m[i], -e);
  }
  return symmetric_eigen4(davenport_k(mw));
}

template <class T> bool from_matrix_all_finite(const mat3<T>& m) noexcept {
  for (std::size_t i = 0; i < 9; ++i)
    if (!std::isfinite(m.m[i])) return false;
  return true;
}

struct from_matrix_messages {
  const char* non_finite;
  const char* bad_tol;
  const char* reflection;
  const char* not_orthogonal;
};

template <class T> result<quaternion<T>> try_from_mat3_checked(const mat3<T>& m, T tol, const from_matrix_messages& msg) noexcept;

}  // namespace detail

/// The unit quaternion q with to_mat3(q) = M, for a rotation matrix M (active,
/// column vectors, column-major storage).  Result in canonical form (w ≥ 0).
///
/// Algorithm: Shepperd (1978, J. Guidance 1(3):223) as refined by Markley
/// (2008, J. Guidance 31(2):440), "largest of four": the four vectors
///   (s + tr, m₂₁−m₁₂, m₀₂−m₂₀, m₁₀−m₀₁),  (m₂₁−m₁₂, s + m₀₀−m₁₁−m₂₂, m₀₁+m₁₀, m₀₂+m₂₀),
///   (m₀₂−m₂₀, m₀₁+m₁₀, s − m₀₀+m₁₁−m₂₂, m₁₂+m₂₁), (m₁₀−m₀₁, m₀₂+m₂₀, m₁₂+m₂₁, s − m₀₀−m₁₁+m₂₂)
/// are 4qᵢ·q for i = w, x, y, z; the one with the largest diagonal candidate
/// (the largest of tr, m₀₀, m₁₁, m₂₂) has the largest |qᵢ| ≥ ½, so it is
/// normalized without cancellation — accurate at and near 180°, where the
/// trace-only formula loses everything.  The "1" of the textbook formulas
/// (4w² = 1 + tr) is written s = ‖M‖_F / √3, which is 1 for a rotation and
/// makes the whole computation homogeneous of degree one in M.
///
/// Accuracy: for M = to_mat3(q) with unit q, the result is q or −q to within
/// 3ε per component (measured over 10⁴ random q: 2.5ε double, 1.5ε float, most
/// of it the rounding of to_mat3 itself), at every angle including 0 and
/// exactly 180° (tests/core/test_from_matrix.cpp).
///
/// Non-rotation input (precondition: M is a rotation; not checked — use
/// `try_from_mat3` to check):
///   - c·R with c > 0 (uniform positive scale): the quaternion of R, to
///     rounding (bit-identical for c a power of two) — every term scales by c
///     and the normalization removes it.  (With the textbook "1" in place of s
///     it would not: 2R would give a different rotation.)
///   - other non-orthogonal M with det > 0 (shear, non-uniform scale, noise):
///     a unit quaternion, finite, but not the quaternion of the nearest
///     rotation; use `from_mat3_orthogonalized` for that.
///   - reflections (det < 0) and singular M: a finite unit quaternion that
///     means nothing.  The zero matrix gives the identity (documented fallback).
/// Never NaN for finite input (the largest candidate is ≥ s > 0).  NaN or
/// infinite entries give a non-finite result.  Does not assume or take any
/// quaternion as input.
/// @code
/// // the columns are the images of x, y, z: a quarter turn about z
/// std::cout << from_mat3(mat3d::from_columns(vec3d{0, 1, 0}, vec3d{-1, 0, 0}, vec3d{0, 0, 1})) << '\n';
/// // → [0.7071067811865475, (0, 0, 0.7071067811865475)]
/// @endcode
template <class T> quaternion<T> from_mat3(const mat3<T>& m) noexcept {
  mat3<T> a = m;
  T ss = 0;
  for (std::size_t i = 0; i < 9; ++i) ss += a.m[i] * a.m[i];
  if (!std::isnormal(ss) && detail::from_matrix_all_finite(a)) {
    // Zero, tiny or huge: rescale by an exact power of two (homogeneous).
    T big = 0;
    for (std::size_t i = 0; i < 9; ++i) big = std::fmax(big, std::fabs(a.m[i]));
    if (big == 0) return quaternion<T>::identity();
    const int e = std::ilogb(big);
    ss = 0;
    for (std::size_t i = 0; i < 9; ++i) {
      a.m[i] = std::ldexp(a.m[i], -e);
      ss += a.m[i] * a.m[i];
    }
  }
  const T s = std::sqrt(ss / T(3));
  const T m00 = a.at(0, 0), m01 = a.at(0, 1), m02 = a.at(0, 2);
  const T m10 = a.at(1, 0), m11 = a.at(1, 1), m12 = a.at(1, 2);
  const T m20 = a.at(2, 0), m21 = a.at(2, 1), m22 = a.at(2, 2);
  const T tr = m00 + m11 + m22;
  quaternion<T> q;
  if (tr >= m00 && tr >= m11 && tr >= m22) {
    q = {s + tr, m21 - m12, m02 - m20, m10 - m01};  // 4w·q
  } else if (m00 >= m11 && m00 >= m22) {
    q = {m21 - m12, s + m00 - m11 - m22, m01 + m10, m02 + m20};  // 4x·q
  } else if (m11 >= m22) {
    q = {m02 - m20, m01 + m10, s - m00 + m11 - m22, m12 + m21};  // 4y·q
  } else {
    q = {m10 - m01, m02 + m20, m12 + m21, s - m00 - m11 + m22};  // 4z·q
  }
  return canonical(normalized(q));
}

/// Checked `from_mat3`: errc::non_finite for a NaN or infinite entry;
/// errc::not_a_rotation when det M ≤ 0 (a reflection or a singular matrix),
/// or when orthogonality_error(M) > tol or |det M − 1| > tol (scaled, sheared
/// or noisy: use `from_mat3_orthogonalized`); errc::invalid_argument when tol
/// is negative or NaN.  Default tol: √ε (3.5e-4 float, 1.5e-8 double).
/// @code
/// const auto r = try_from_mat3(mat3d::from_rows(2, 0, 0, 0, 1, 0, 0, 0, 1));
/// std::cout << to_string(r.error().code) << '\n';
/// // → not_a_rotation
/// @endcode
template <class T> result<quaternion<T>> try_from_mat3(const mat3<T>& m, typename mat3<T>::value_type tol = detail::from_matrix_default_tolerance<T>()) noexcept {
  return detail::try_from_mat3_checked(
      m, tol,
      {"from_mat3: `m` has a NaN or infinite entry", "from_mat3: `tol` is negative or NaN",
       "from_mat3: `m` has determinant <= 0 (a reflection or singular), not a rotation",
       "from_mat3: `m` is not orthogonal with determinant 1 within `tol` (see from_mat3_orthogonalized)"});
}

/// The quaternion of the upper-left 3×3 block of a column-major homogeneous
/// matrix.  The translation column m[12..14] and the bottom row are NOT
/// read: a rigid motion loses its translation here.  For the whole motion
/// use `pose_from_mat4` / `try_pose_from_mat4` (trs.hpp), for a scaled one
/// `decompose_trs`; `try_from_mat4_without_translation` reports a
/// translation instead of dropping it.  Same precondition, algorithm,
/// fallbacks and accuracy as `from_mat3`.
/// @code
/// const mat4d m = to_mat4(from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0)), vec3d{5, 6, 7});
/// std::cout << from_mat4(m) << '\n';
/// // → [0.7071067811865476, (0, 0, 0.7071067811865475)]
/// @endcode
template <class T> quaternion<T> from_mat4(const mat4<T>& m) noexcept { return from_mat3(m.linear()); }

/// Checked `from_mat4`: the checks of `try_from_mat3` on the upper-left 3×3
/// block (entries outside it are not inspected).
/// @code
/// const mat4d m = to_mat4(quatd{0, 1, 0, 0}, vec3d{5, 6, 7});
/// std::cout << try_from_mat4(m).value() << '\n';
/// // → [0, (1, 0, 0)]
/// @endcode
template <class T> result<quaternion<T>> try_from_mat4(const mat4<T>& m, typename mat4<T>::value_type tol = detail::from_matrix_default_tolerance<T>()) noexcept {
  return detail::try_from_mat3_checked(
      m.linear(), tol,
      {"from_mat4: the 3x3 block of `m` has a NaN or infinite entry", "from_mat4: `tol` is negative or NaN",
       "from_mat4: the 3x3 block of `m` has determinant <= 0 (a reflection or singular), not a rotation",
       "from_mat4: the 3x3 block of `m` is not orthogonal with determinant 1 within `tol`"});
}

/// Checked `from_mat4` for a matrix that must be a pure rotation: the checks
/// of `try_from_mat4`, and errc::invalid_argument when the translation
/// m[12..14] is not zero within tol ("use pose_from_mat4") or the bottom row
/// is not (0, 0, 0, 1) within tol (a projective matrix).
/// @code
/// const auto r = try_from_mat4_without_translation(to_mat4(quatd::identity(), vec3d{5, 6, 7}));
/// std::cout << to_string(r.error().code) << '\n';
/// // → invalid_argument
/// @endcode
template <class T> result<quaternion<T>> try_from_mat4_without_translation(const mat4<T>& m, T tol = detail::from_matrix_default_tolerance<T>()) noexcept {
  for (std::size_t i = 0; i < 16; ++i)
    if (!std::isfinite(m.m[i])) return error{errc::non_finite, "from_mat4: `m` has a NaN or infinite entry"};
  if (!(tol >= 0)) return error{errc::invalid_argument, "from_mat4: `tol` is negative or NaN"};
  if (!(std::fabs(m.m[12]) <= tol && std::fabs(m.m[13]) <= tol && std::fabs(m.m[14]) <= tol))
    return error{errc::invalid_argument, "from_mat4: `m` has a translation, which a quaternion cannot hold (use pose_from_mat4)"};
  if (!(std::fabs(m.m[3]) <= tol && std::fabs(m.m[7]) <= tol && std::fabs(m.m[11]) <= tol && std::fabs(m.m[15] - T(1)) <= tol))
    return error{errc::invalid_argument, "from_mat4: the bottom row of `m` is not (0, 0, 0, 1): a projective matrix"};
  return try_from_mat4(m, tol);
}

/// The quaternion of the rotation nearest to M in the Frobenius norm: the
/// proper rotation R minimizing ‖M − R‖_F, i.e. maximizing tr(RᵀM).  For
/// det M > 0 this is the orthogonal factor of the polar decomposition M = R P
/// (what an SVD projection U Vᵀ gives), for any amount of scale, shear or
/// noise; for a rotation M it is exactly `from_mat3(M)` (to a few ε).
/// For det M ≤ 0 it is still the nearest *proper* rotation (U diag(1, 1, −1) Vᵀ,
/// as in Kabsch's algorithm).  Result canonical (w ≥ 0).
///
/// Algorithm: Bar-Itzhack (2000, J. Guidance 23(6):1085): q is the eigenvector
/// of the largest eigenvalue of the symmetric 4×4 matrix K(M) with
/// qᵀKq = tr(R(q)ᵀM) (see detail::davenport_k; the same K as Davenport's
/// q-method for B = M), solved by cyclic Jacobi in double (long double for
/// long double input).  About 10× the cost of `from_mat3`.
///
/// Accuracy: within about ε·σ₁/(σ₂ + σ₃') of the exact answer (σ the singular
/// values of M, σ₃' carrying the sign of det M); a few ε for near-rotations;
/// float results are the double answer rounded.
///
/// Not unique when σ₂ + σ₃' = 0 (rank ≤ 1, or det < 0 with σ₂ = σ₃): then the
/// result is one of the nearest rotations, chosen deterministically.  The zero
/// matrix gives the identity (documented fallback; `try_` reports it).  NaN or
/// infinite entries give a NaN result.
/// @code
/// // a rotation with rounding noise, scaled by 2: the nearest rotation
/// const mat3d noisy = mat3d::from_rows(0, -2, 0, 2.001, 0, 0, 0, 0, 2);
/// std::cout << format(from_mat3_orthogonalized(noisy), notation::array_wxyz, 6) << '\n';
/// // → [0.707107, 0, 0, 0.707107]
/// @endcode
template <class T> quaternion<T> from_mat3_orthogonalized(const mat3<T>& m) noexcept {
  const auto eig = detail::nearest_rotation_eigen(m);
  const auto& v = eig.vector;  // unit in the work type
  return canonical(quaternion<T>{static_cast<T>(v[0]), static_cast<T>(v[1]), static_cast<T>(v[2]), static_cast<T>(v[3])});
}

/// Checked `from_mat3_orthogonalized`: errc::non_finite for a NaN or infinite
/// entry, errc::zero_norm for the zero matrix (which has no nearest rotation).
/// @code
/// const mat3d zero = mat3d::from_rows(0, 0, 0, 0, 0, 0, 0, 0, 0);
/// std::cout << to_string(try_from_mat3_orthogonalized(zero).error().code) << '\n';
/// // → zero_norm
/// @endcode
template <class T> result<quaternion<T>> try_from_mat3_orthogonalized(const mat3<T>& m) noexcept {
  if (!detail::from_matrix_all_finite(m)) return error{errc::non_finite, "from_mat3_orthogonalized: `m` has a NaN or infinite entry"};
  bool zero = true;
  for (std::size_t i = 0; i < 9; ++i) zero = zero && m.m[i] == 0;
  if (zero) return error{errc::zero_norm, "from_mat3_orthogonalized: `m` is the zero matrix"};
  return from_mat3_orthogonalized(m);
}

namespace detail {
template <class T> result<quaternion<T>> try_from_mat3_checked(const mat3<T>& m, T tol, const from_matrix_messages& msg) noexcept {
  if (!from_matrix_all_finite(m)) return error{errc::non_finite, msg.non_finite};
  if (!(tol >= 0)) return error{errc::invalid_argument, msg.bad_tol};
  const T det = determinant(m);
  if (!(det > 0)) return error{errc::not_a_rotation, msg.reflection};
  if (!(orthogonality_error(m) <= tol) || !(std::fabs(det - T(1)) <= tol)) return error{errc::not_a_rotation, msg.not_orthogonal};
  return from_mat3(m);
}
}  // namespace detail

}  // namespace quatkit
