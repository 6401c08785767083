// quatkit/trs.hpp — 4×4 homogeneous matrices of rigid motions and of
// translation–rotation–scale (TRS) transforms, both ways.
//
// Matrices are column-major with the translation in m[12..14] (matrix.hpp;
// three.js's Matrix4.elements, gl-matrix's mat4, glTF's node.matrix) and act
// on column vectors.  A TRS transform is M = T · R · S: scale along the local
// axes first, then rotate, then translate, as glTF nodes and three.js's
// Matrix4.compose define it, so M's columns are s₀ R e₀, s₁ R e₁, s₂ R e₂, t.
//
// Decomposition handles what a TRS can be and reports what it cannot:
//   - a negative determinant (a reflection) is folded into the x scale:
//     scale.x < 0, the rotation proper (as three.js's Matrix4.decompose);
//   - a sheared matrix (columns not orthogonal) or a projective one (bottom
//     row not 0 0 0 1) is reported by `try_decompose_trs` (errc::not_a_rotation
//     / errc::invalid_argument), never silently decomposed;
//   - a zero scale is reported (errc::zero_norm): its axis has no direction.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

#include "from_matrix.hpp"
#include "matrix.hpp"
#include "pose.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "to_matrix.hpp"
#include "vec3.hpp"

namespace quatkit {

/// A translation, a rotation (unit quaternion) and scales along the local
/// axes: x ↦ R (s ⊙ x) + t.  Default: the identity (scale 1).
template <class T>
struct trs {
  vec3<T> translation{};
  quaternion<T> rotation{};
  vec3<T> scale{1, 1, 1};

  /// Exact, component-wise equality.
  friend constexpr bool operator==(const trs& a, const trs& b) noexcept {
    return a.translation == b.translation && a.rotation == b.rotation && a.scale == b.scale;
  }
  friend constexpr bool operator!=(const trs& a, const trs& b) noexcept { return !(a == b); }
};

/// The 4×4 of a pose, [R t; 0 1], column-major.  Assumes a unit rotation.
template <class T> constexpr mat4<T> to_mat4(const pose<T>& p) noexcept { return to_mat4(p.rotation, p.translation); }

/// The pose of a rigid 4×4: rotation from the upper-left 3×3 block
/// (`from_mat3`, canonical w ≥ 0), translation m[12..14].  The bottom row
/// is not read.  Same precondition and fallbacks as `from_mat3`; use
/// `try_pose_from_mat4` to check.
/// @code
/// const mat4d m = to_mat4(from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0)), vec3d{5, 6, 7});
/// std::cout << format(pose_from_mat4(m)) << '\n';
/// // → {q: [0.7071067811865476, (0, 0, 0.7071067811865475)], t: (5, 6, 7)}
/// @endcode
template <class T> pose<T> pose_from_mat4(const mat4<T>& m) noexcept {
  return {from_mat3(m.linear()), {m.m[12], m.m[13], m.m[14]}};
}

namespace detail {
template <class T> bool mat4_all_finite(const mat4<T>& m) noexcept {
  for (std::size_t i = 0; i < 16; ++i)
    if (!std::isfinite(m.m[i])) return false;
  return true;
}
/// True when the bottom row is (0, 0, 0, 1) within tol: an affine matrix.
template <class T> bool mat4_is_affine(const mat4<T>& m, T tol) noexcept {
  return std::fabs(m.m[3]) <= tol && std::fabs(m.m[7]) <= tol && std::fabs(m.m[11]) <= tol && std::fabs(m.m[15] - T(1)) <= tol;
}
}  // namespace detail

/// Checked `pose_from_mat4`: errc::non_finite for a NaN or infinite entry;
/// errc::invalid_argument for a bottom row other than (0, 0, 0, 1) within tol
/// (a projective matrix) or a negative / NaN tol; errc::not_a_rotation when
/// the 3×3 block is not a rotation within tol (scaled, sheared or
/// reflected: use `try_decompose_trs`).  Default tol: √ε.
/// @code
/// mat4d m = to_mat4(quatd::identity(), vec3d{5, 6, 7});
/// m.at(0, 0) = 2;  // scaled: not a rigid motion
/// std::cout << to_string(try_pose_from_mat4(m).error().code) << '\n';
/// // → not_a_rotation
/// @endcode
template <class T> result<pose<T>> try_pose_from_mat4(const mat4<T>& m, T tol = detail::from_matrix_default_tolerance<T>()) noexcept {
  if (!detail::mat4_all_finite(m)) return error{errc::non_finite, "pose_from_mat4: `m` has a NaN or infinite entry"};
  if (!(tol >= 0)) return error{errc::invalid_argument, "pose_from_mat4: `tol` is negative or NaN"};
  if (!detail::mat4_is_affine(m, tol)) return error{errc::invalid_argument, "pose_from_mat4: the bottom row of `m` is not (0, 0, 0, 1): a projective matrix"};
  const result<quaternion<T>> q = try_from_mat3(m.linear(), tol);
  if (!q) return error{errc::not_a_rotation, "pose_from_mat4: the 3x3 block of `m` is not a rotation within `tol` (scaled, sheared or reflected: see decompose_trs)"};
  return pose<T>{*q, {m.m[12], m.m[13], m.m[14]}};
}

/// M = T · R · S, column-major: columns sᵢ R eᵢ and t, bottom row 0 0 0 1.
/// Assumes a unit rotation; any scales (negative ones reflect).
template <class T> constexpr mat4<T> to_mat4(const trs<T>& a) noexcept {
  mat4<T> m = to_mat4(a.rotation, a.translation);
  const T s[3] = {a.scale.x, a.scale.y, a.scale.z};
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t r = 0; r < 3; ++r) m.m[c * 4 + r] *= s[c];
  return m;
}

namespace detail {
struct trs_parts_status {
  bool zero_scale = false;
};
/// The TRS reading of an affine matrix: scales are the column lengths, the
/// x scale negative when det < 0, the rotation the normalized columns.
template <class T> trs<T> decompose_trs_parts(const mat4<T>& m, mat3<T>& unit_columns, trs_parts_status& status) noexcept {
  trs<T> out;
  out.translation = {m.m[12], m.m[13], m.m[14]};
  const mat3<T> l = m.linear();
  T s[3];
  for (std::size_t c = 0; c < 3; ++c) s[c] = norm(l.column(c));
  if (determinant(l) < 0) s[0] = -s[0];
  for (std::size_t c = 0; c < 3; ++c) {
    if (s[c] == 0) {
      status.zero_scale = true;
      continue;  // the column stays zero; the identity column below keeps it finite
    }
    for (std::size_t r = 0; r < 3; ++r) unit_columns.at(r, c) = l.at(r, c) / s[c];
  }
  out.scale = {s[0], s[1], s[2]};
  return out;
}
}  // namespace detail

/// The TRS of an affine 4×4 (bottom row assumed 0 0 0 1, not read): scales
/// are the lengths of the first three columns, a negative determinant makes
/// scale.x negative (the rotation stays proper), the rotation is that of the
/// normalized columns (`from_mat3`, canonical w ≥ 0), the translation m[12..14].
/// to_mat4(decompose_trs(M)) = M to rounding for every M = T·R·S.
/// Precondition: M is a TRS (no shear, no zero scale).  Fallbacks, finite:
/// a zero column keeps scale 0 and the identity's column in its place; a
/// sheared block gives a unit quaternion that is not the "rotation" of any
/// TRS.  `try_decompose_trs` reports both.
/// @code
/// // M = T·R·S, as glTF and three.js compose it
/// mat4d m = to_mat4(from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0)), vec3d{1, 2, 3});
/// for (int c = 0; c < 3; ++c) for (int r = 0; r < 3; ++r) m.at(r, c) *= 2.0;
/// const trs<double> d = decompose_trs(m);
/// std::cout << d.scale.x << ' ' << d.scale.y << ' ' << d.scale.z << ' ' << degrees_from_radians(angle(d.rotation)) << ' ' << d.translation.x << '\n';
/// // → 2 2 2 90 1
/// @endcode
template <class T> trs<T> decompose_trs(const mat4<T>& m) noexcept {
  mat3<T> unit_columns = mat3<T>::identity();
  detail::trs_parts_status status;
  trs<T> out = detail::decompose_trs_parts(m, unit_columns, status);
  out.rotation = from_mat3(unit_columns);
  return out;
}

/// Checked `decompose_trs`: errc::non_finite for a NaN or infinite entry;
/// errc::invalid_argument for a projective matrix (bottom row not 0 0 0 1
/// within tol) or a negative / NaN tol; errc::zero_norm when a column of the
/// 3×3 block is zero (a zero scale); errc::not_a_rotation when the
/// normalized columns are not orthogonal within tol (a sheared matrix, or a
/// non-uniform scale applied after the rotation).  Default tol: √ε.
/// @code
/// mat4d m = mat4d::identity();
/// m.at(2, 2) = 0;  // a zero scale: no rotation to find
/// std::cout << try_decompose_trs(m).has_value() << '\n';
/// // → 0
/// @endcode
template <class T> result<trs<T>> try_decompose_trs(const mat4<T>& m, T tol = detail::from_matrix_default_tolerance<T>()) noexcept {
  if (!detail::mat4_all_finite(m)) return error{errc::non_finite, "decompose_trs: `m` has a NaN or infinite entry"};
  if (!(tol >= 0)) return error{errc::invalid_argument, "decompose_trs: `tol` is negative or NaN"};
  if (!detail::mat4_is_affine(m, tol)) return error{errc::invalid_argument, "decompose_trs: the bottom row of `m` is not (0, 0, 0, 1): a projective matrix"};
  mat3<T> unit_columns = mat3<T>::identity();
  detail::trs_parts_status status;
  trs<T> out = detail::decompose_trs_parts(m, unit_columns, status);
  if (status.zero_scale) return error{errc::zero_norm, "decompose_trs: a column of the 3x3 block of `m` is zero (a zero scale)"};
  if (!(orthogonality_error(unit_columns) <= tol)) return error{errc::not_a_rotation, "decompose_trs: the columns of `m` are not orthogonal within `tol` (a sheared matrix)"};
  out.rotation = from_mat3(unit_columns);
  return out;
}

}  // namespace quatkit
