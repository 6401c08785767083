// quatkit/to_matrix.hpp — quaternion → rotation matrix (sheet, section 6).
#pragma once

#include "algebra.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"

namespace quatkit {

/// The sheet's 3×3 matrix M_q for q = [s, (x, y, z)], exactly as written:
///
///     | 1 − 2y² − 2z²   2xy − 2sz       2xz + 2sy     |
///     | 2xy + 2sz       1 − 2x² − 2z²   2yz − 2sx     |
///     | 2xz − 2sy       2yz + 2sx       1 − 2x² − 2y² |
///
/// so that M_q v = q v q⁻¹ for unit q (active rotation of column vectors).
/// Assumes a unit quaternion: for ‖q‖ ≠ 1 the result is
/// ‖q‖² R + (1 − ‖q‖²) I (R the rotation of q/‖q‖), which is not orthogonal
/// and does not preserve distances (sheet, note 8; measure it with
/// `orthogonality_error`).  Use `to_mat3_normalized` for a rotation matrix
/// from any non-zero q.  Stored column-major (see matrix.hpp).
/// @code
/// const mat3d m = to_mat3(from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0)));
/// for (double v : m.to_row_major()) std::cout << std::round(v) << ' ';
/// std::cout << '\n';
/// // → 0 -1 0 1 0 0 0 0 1
/// @endcode
template <class T> constexpr mat3<T> to_mat3(const quaternion<T>& q) noexcept {
  const T s = q.w, x = q.x, y = q.y, z = q.z;
  const T xx = x * x, yy = y * y, zz = z * z;
  const T xy = x * y, xz = x * z, yz = y * z, sx = s * x, sy = s * y, sz = s * z;
  return mat3<T>::from_rows(1 - 2 * (yy + zz), 2 * (xy - sz), 2 * (xz + sy),
                            2 * (xy + sz), 1 - 2 * (xx + zz), 2 * (yz - sx),
                            2 * (xz - sy), 2 * (yz + sx), 1 - 2 * (xx + yy));
}

namespace detail {
template <class T> QUATKIT_DETAIL_RARE mat3<T> to_mat3_normalized_rare(const quaternion<T>& q, T n2) noexcept;
}  // namespace detail

/// The rotation matrix of q / ‖q‖ for any non-zero q, computed as
/// M = I + 2/‖q‖² (…) without forming the normalized q.  Orthogonal with
/// det 1 whatever the norm, for every finite non-zero q: a q whose ‖q‖² is
/// out of the normal range (tiny, subnormal, near the largest value) is
/// first scaled by an exact power of two.  Precondition: q ≠ 0 (zero gives
/// the identity).  NaN/inf components give a NaN matrix.
/// @code
/// // 2q: the same rotation; to_mat3 would scale by 4
/// std::cout << is_rotation(to_mat3_normalized(quatd{2, 0, 0, 2}), 1e-12) << ' ' << is_rotation(to_mat3(quatd{2, 0, 0, 2}), 1e-12) << '\n';
/// // → 1 0
/// @endcode
template <class T> constexpr mat3<T> to_mat3_normalized(const quaternion<T>& q) noexcept {
  const T n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  if (!detail::square_sum_in_range(n2)) {
    if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) return mat3<T>::identity();  // the fallback (constexpr, too)
    return detail::to_mat3_normalized_rare(q, n2);
  }
  const T k = 2 / n2;
  const T s = q.w, x = q.x, y = q.y, z = q.z;
  const T xx = x * x, yy = y * y, zz = z * z;
  const T xy = x * y, xz = x * z, yz = y * z, sx = s * x, sy = s * y, sz = s * z;
  return mat3<T>::from_rows(1 - k * (yy + zz), k * (xy - sz), k * (xz + sy),
                            k * (xy + sz), 1 - k * (xx + zz), k * (yz - sx),
                            k * (xz - sy), k * (yz + sx), 1 - k * (xx + yy));
}

namespace detail {
// Off the common path (q ≠ 0): NaN propagation, or the matrix of
// 2^−e q, whose ‖·‖² is in [1, 16) (found by tests/core/test_magnitudes.cpp:
// 2/‖q‖² overflowed to the identity for ‖q‖ < 1e-154, or gave NaN near max).
template <class T> QUATKIT_DETAIL_RARE mat3<T> to_mat3_normalized_rare(const quaternion<T>& q, T n2) noexcept {
  if (!is_finite(q)) {
    const T nan = n2 - n2;  // NaN for a NaN or infinite n2
    return mat3<T>::from_rows(nan, nan, nan, nan, nan, nan, nan, nan, nan);
  }
  const quaternion<T> u = times_pow2(q, -binade_exponent(q));  // ‖u‖² in [1, 16): the common path, not the rare one
  return to_mat3_normalized(u);
}
}  // namespace detail

/// The 4×4 homogeneous form of M_q (no translation), column-major.  Same
/// assumption as `to_mat3`: unit q.
/// @code
/// const mat4d m = to_mat4(quatd::identity(), vec3d{1, 2, 3});
/// for (double v : m.to_column_major()) std::cout << v << ' ';
/// std::cout << '\n';
/// // → 1 0 0 0 0 1 0 0 0 0 1 0 1 2 3 1
/// @endcode
template <class T> constexpr mat4<T> to_mat4(const quaternion<T>& q) noexcept {
  const mat3<T> r = to_mat3(q);
  return mat4<T>::from_column_major({r.m[0], r.m[1], r.m[2], 0, r.m[3], r.m[4], r.m[5], 0,
                                     r.m[6], r.m[7], r.m[8], 0, 0, 0, 0, 1});
}

/// The 4×4 rigid transform "rotate by q, then translate by t", column-major.
template <class T> constexpr mat4<T> to_mat4(const quaternion<T>& q, const vec3<T>& t) noexcept {
  mat4<T> r = to_mat4(q);
  r.m[12] = t.x;
  r.m[13] = t.y;
  r.m[14] = t.z;
  return r;
}

}  // namespace quatkit
