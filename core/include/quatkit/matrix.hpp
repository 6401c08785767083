// quatkit/matrix.hpp — 3×3 and 4×4 matrices, stored column-major.
//
// Column-major is the layout of OpenGL/WebGL, gl-matrix, three.js's
// `elements`, GLM and Eigen's default: `m[col * 3 + row]`, so a mat3's nine
// scalars can be handed to `uniformMatrix3fv` as they are.  Always index
// through `at(row, col)` or build with `from_rows` / `from_columns` to keep
// the layout out of your code.  Matrices act on column vectors: v' = M v.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "vec3.hpp"

namespace quatkit {

/// A 3×3 matrix, column-major storage.  Default: the identity.
template <class T>
struct mat3 {
  using value_type = T;
  std::array<T, 9> m{1, 0, 0, 0, 1, 0, 0, 0, 1};

  /// Element at (row, col), 0-based.
  /// @code
  /// const mat3d m = to_mat3(from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0)));
  /// // row 1, column 0: the y of the image of +x
  /// std::cout << m.at(1, 0) << '\n';
  /// // → 1
  /// @endcode
  constexpr T& at(std::size_t row, std::size_t col) noexcept { return m[col * 3 + row]; }
  constexpr const T& at(std::size_t row, std::size_t col) const noexcept { return m[col * 3 + row]; }

  /// From nine values given row by row, as a matrix is written on paper.
  /// @code
  /// const mat3d m = mat3d::from_rows(0, -1, 0,
  ///                                  1,  0, 0,
  ///                                  0,  0, 1);
  /// std::cout << from_mat3(m) << '\n';
  /// // → [0.7071067811865475, (0, 0, 0.7071067811865475)]
  /// @endcode
  static constexpr mat3 from_rows(T r0c0, T r0c1, T r0c2, T r1c0, T r1c1, T r1c2, T r2c0, T r2c1, T r2c2) noexcept {
    return mat3{{r0c0, r1c0, r2c0, r0c1, r1c1, r2c1, r0c2, r1c2, r2c2}};
  }
  /// From nine values in column-major order (the storage order).
  /// @code
  /// const mat3d m = mat3d::from_column_major({0, 1, 0, -1, 0, 0, 0, 0, 1});
  /// std::cout << m.at(0, 1) << '\n';
  /// // → -1
  /// @endcode
  static constexpr mat3 from_column_major(const std::array<T, 9>& a) noexcept { return mat3{a}; }
  /// From nine values in row-major order (numpy's and scipy's `as_matrix()` order).
  /// @code
  /// // numpy / scipy order
  /// const mat3d m = mat3d::from_row_major({0, -1, 0, 1, 0, 0, 0, 0, 1});
  /// std::cout << m.at(0, 1) << ' ' << from_mat3(m) << '\n';
  /// // → -1 [0.7071067811865475, (0, 0, 0.7071067811865475)]
  /// @endcode
  static constexpr mat3 from_row_major(const std::array<T, 9>& a) noexcept {
    return from_rows(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8]);
  }
  /// The matrix whose columns are c0, c1, c2 (the images of x, y, z for a rotation).
  /// @code
  /// const mat3d m = mat3d::from_columns(vec3d{0, 1, 0}, vec3d{-1, 0, 0}, vec3d{0, 0, 1});
  /// std::cout << from_mat3(m) << '\n';
  /// // → [0.7071067811865475, (0, 0, 0.7071067811865475)]
  /// @endcode
  static constexpr mat3 from_columns(const vec3<T>& c0, const vec3<T>& c1, const vec3<T>& c2) noexcept {
    return mat3{{c0.x, c0.y, c0.z, c1.x, c1.y, c1.z, c2.x, c2.y, c2.z}};
  }
  /// The 3×3 identity.
  /// @code
  /// std::cout << from_mat3(mat3d::identity()) << ' ' << determinant(mat3d::identity()) << '\n';
  /// // → [1, (0, 0, 0)] 1
  /// @endcode
  static constexpr mat3 identity() noexcept { return mat3{}; }

  /// The nine numbers, column-major (as stored).
  /// @code
  /// for (double v : mat3d::from_rows(1, 2, 3, 4, 5, 6, 7, 8, 9).to_column_major()) std::cout << v << ' ';
  /// std::cout << '\n';
  /// // → 1 4 7 2 5 8 3 6 9
  /// @endcode
  constexpr std::array<T, 9> to_column_major() const noexcept { return m; }
  /// The nine numbers, row-major (numpy's order).
  /// @code
  /// for (double v : mat3d::from_rows(1, 2, 3, 4, 5, 6, 7, 8, 9).to_row_major()) std::cout << v << ' ';
  /// std::cout << '\n';
  /// // → 1 2 3 4 5 6 7 8 9
  /// @endcode
  constexpr std::array<T, 9> to_row_major() const noexcept {
    return {m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]};
  }
  /// Column c as a vector (for a rotation: the image of axis c).
  /// @code
  /// const vec3d c = to_mat3(from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0))).column(0);
  /// std::cout << std::round(c.x) << ' ' << c.y << ' ' << c.z << '\n';
  /// // → 0 1 0
  /// @endcode
  constexpr vec3<T> column(std::size_t c) const noexcept { return {m[c * 3], m[c * 3 + 1], m[c * 3 + 2]}; }
  /// Row r as a vector.
  /// @code
  /// const vec3d r = mat3d::from_rows(1, 2, 3, 4, 5, 6, 7, 8, 9).row(1);
  /// std::cout << r.x << ' ' << r.y << ' ' << r.z << '\n';
  /// // → 4 5 6
  /// @endcode
  constexpr vec3<T> row(std::size_t r) const noexcept { return {m[r], m[3 + r], m[6 + r]}; }

  friend constexpr bool operator==(const mat3& a, const mat3& b) noexcept {
    for (std::size_t i = 0; i < 9; ++i)
      if (a.m[i] != b.m[i]) return false;
    return true;
  }
  friend constexpr bool operator!=(const mat3& a, const mat3& b) noexcept { return !(a == b); }
};

/// A 4×4 homogeneous matrix, column-major storage (translation in m[12..14]).
template <class T>
struct mat4 {
  using value_type = T;
  std::array<T, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

  /// Element (row, col), column-major storage: m[col * 4 + row].
  /// @code
  /// const mat4d m = to_mat4(quatd::identity(), vec3d{1, 2, 3});
  /// std::cout << m.at(0, 3) << ' ' << m.at(1, 3) << ' ' << m.at(2, 3) << '\n';
  /// // → 1 2 3
  /// @endcode
  constexpr T& at(std::size_t row, std::size_t col) noexcept { return m[col * 4 + row]; }
  constexpr const T& at(std::size_t row, std::size_t col) const noexcept { return m[col * 4 + row]; }
  /// The 4×4 identity.
  /// @code
  /// std::cout << from_mat4(mat4d::identity()) << '\n';
  /// // → [1, (0, 0, 0)]
  /// @endcode
  static constexpr mat4 identity() noexcept { return mat4{}; }
  /// From sixteen numbers, column-major (OpenGL, gl-matrix, three.js `elements`; translation in 12, 13, 14).
  /// @code
  /// const mat4d m = mat4d::from_column_major({0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1});
  /// std::cout << from_mat4(m) << '\n';
  /// // → [0.7071067811865475, (0, 0, 0.7071067811865475)]
  /// @endcode
  static constexpr mat4 from_column_major(const std::array<T, 16>& a) noexcept { return mat4{a}; }
  /// The sixteen numbers, column-major (as stored).
  /// @code
  /// const auto a = to_mat4(quatd::identity(), vec3d{1, 2, 3}).to_column_major();
  /// std::cout << a[12] << ' ' << a[13] << ' ' << a[14] << '\n';
  /// // → 1 2 3
  /// @endcode
  constexpr std::array<T, 16> to_column_major() const noexcept { return m; }
  /// The sixteen numbers, row-major (numpy's order: translation in 3, 7, 11).
  /// @code
  /// const auto a = to_mat4(quatd::identity(), vec3d{1, 2, 3}).to_row_major();
  /// std::cout << a[3] << ' ' << a[7] << ' ' << a[11] << '\n';
  /// // → 1 2 3
  /// @endcode
  constexpr std::array<T, 16> to_row_major() const noexcept {
    std::array<T, 16> r{};
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = 0; j < 4; ++j) r[i * 4 + j] = m[j * 4 + i];
    return r;
  }
  /// The upper-left 3×3 block.
  /// @code
  /// const mat4d m = to_mat4(from_axis_angle(vec3d{1, 0, 0}, radians_from_degrees(90.0)), vec3d{1, 2, 3});
  /// std::cout << is_rotation(m.linear(), 1e-12) << '\n';
  /// // → 1
  /// @endcode
  constexpr mat3<T> linear() const noexcept {
    return mat3<T>{{m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]}};
  }

  friend constexpr bool operator==(const mat4& a, const mat4& b) noexcept {
    for (std::size_t i = 0; i < 16; ++i)
      if (a.m[i] != b.m[i]) return false;
    return true;
  }
  friend constexpr bool operator!=(const mat4& a, const mat4& b) noexcept { return !(a == b); }
};

using mat3f = mat3<float>;
using mat3d = mat3<double>;
using mat4f = mat4<float>;
using mat4d = mat4<double>;

/// Matrix product A B.
template <class T> constexpr mat3<T> operator*(const mat3<T>& a, const mat3<T>& b) noexcept {
  mat3<T> r{{0, 0, 0, 0, 0, 0, 0, 0, 0}};
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t rr = 0; rr < 3; ++rr) r.at(rr, c) += a.at(rr, k) * b.at(k, c);
  return r;
}
/// Matrix–vector product M v (v a column vector).
template <class T> constexpr vec3<T> operator*(const mat3<T>& a, const vec3<T>& v) noexcept {
  return {a.at(0, 0) * v.x + a.at(0, 1) * v.y + a.at(0, 2) * v.z,
          a.at(1, 0) * v.x + a.at(1, 1) * v.y + a.at(1, 2) * v.z,
          a.at(2, 0) * v.x + a.at(2, 1) * v.y + a.at(2, 2) * v.z};
}
/// Aᵀ; for a rotation matrix also its inverse.
/// @code
/// const mat3d m = to_mat3(from_axis_angle(vec3d{0, 0, 1}, 0.5));
/// std::cout << orthogonality_error(m * transpose(m)) << '\n';
/// // → 0
/// @endcode
template <class T> constexpr mat3<T> transpose(const mat3<T>& a) noexcept {
  return mat3<T>::from_column_major(a.to_row_major());
}
/// det A: 1 for a rotation, −1 for a reflection.
/// @code
/// std::cout << determinant(mat3d::from_rows(1, 0, 0, 0, 1, 0, 0, 0, -1)) << '\n';
/// // → -1
/// @endcode
template <class T> constexpr T determinant(const mat3<T>& a) noexcept {
  return dot(a.column(0), cross(a.column(1), a.column(2)));
}

/// How far M is from orthogonal: max |(MᵀM − I)ᵢⱼ| (0 for a rotation or a
/// reflection).  For a non-unit q the sheet's M_q = ‖q‖² R + (1 − ‖q‖²) I,
/// with R the rotation of q/‖q‖: it is orthogonal only when R = I or ‖q‖ = 1
/// (sheet, note 8), and this measures by how much it is not.
/// @code
/// std::cout << orthogonality_error(mat3d::identity()) << ' ' << orthogonality_error(mat3d::from_rows(2, 0, 0, 0, 1, 0, 0, 0, 1)) << '\n';
/// // → 0 3
/// @endcode
template <class T> T orthogonality_error(const mat3<T>& a) noexcept {
  const mat3<T> g = transpose(a) * a;
  T e = 0;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) {
      const T d = std::fabs(g.at(r, c) - (r == c ? T(1) : T(0)));
      if (d > e || d != d) e = d;  // keeps a NaN once seen (fmax would drop it)
    }
  return e;
}

/// True when M is a proper rotation within tol: orthogonality_error ≤ tol and |det − 1| ≤ tol.
/// @code
/// // a reflection is orthogonal but not a rotation
/// std::cout << is_rotation(mat3d::identity(), 1e-12) << ' ' << is_rotation(mat3d::from_rows(1, 0, 0, 0, 1, 0, 0, 0, -1), 1e-12) << '\n';
/// // → 1 0
/// @endcode
template <class T> bool is_rotation(const mat3<T>& a, typename mat3<T>::value_type tol) noexcept {
  return orthogonality_error(a) <= tol && std::fabs(determinant(a) - T(1)) <= tol;
}

}  // namespace quatkit
