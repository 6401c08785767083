// quatkit/interop/glm.hpp — quatkit's values to and from GLM's (0.9.9 or
// later): glm::qua (glm::quat, glm::dquat), glm::vec3, glm::mat3, glm::mat4.
// Header-only; not included by <quatkit/quatkit.hpp>, so the core never needs
// GLM.  Include it where you already include GLM.
//
// The traps it removes: GLM's quaternion *stores* x, y, z, w (w, x, y, z
// with GLM_FORCE_QUAT_DATA_WXYZ), and `glm::value_ptr(q)` follows the
// storage; its four-scalar constructor takes w first, `glm::quat(w, x, y, z)`,
// except in GLM 1.0 with GLM_FORCE_QUAT_DATA_XYZW, where it is
// `glm::quat(x, y, z, w)` (GLM 1.0's `glm::quat::wxyz(w, x, y, z)` names it).  These functions neither call
// GLM's quaternion constructor nor read its memory: they read and write q.w,
// q.x, q.y, q.z by name, and matrices by (column, row), so they give the same
// rotation under every one of those settings.
//
// The conventions agree, so no value changes on the way: Hamilton product,
// active rotations of column vectors (GLM's `q * v` is quatkit's
// `rotate(q, v)`, `glm::mat3_cast(q)` is `to_mat3(q)`), column-major
// matrices, radians.  tests/core/test_interop_glm.cpp checks this against
// GLM itself, with and without GLM_FORCE_QUAT_DATA_WXYZ.
#pragma once

#include <cstddef>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "../matrix.hpp"
#include "../quaternion.hpp"
#include "../vec3.hpp"

namespace quatkit {

/// The quaternion of a GLM quaternion, component by name.
/// @code
/// const glm::quat g = glm::angleAxis(radians_from_degrees(90.0f), glm::vec3(0, 0, 1));
/// std::cout << format(from_glm(g), notation::array_wxyz, 6) << '\n';
/// // → [0.707107, 0, 0, 0.707107]
/// @endcode
template <class T, glm::qualifier Q> quaternion<T> from_glm(const glm::qua<T, Q>& q) noexcept {
  return quaternion<T>::from_wxyz(q.w, q.x, q.y, q.z);
}

/// The GLM quaternion of q, components assigned by name (no constructor,
/// whose argument order depends on GLM's version and configuration).
/// @code
/// const glm::quat g = to_glm(from_axis_angle(vec3f{0, 0, 1}, radians_from_degrees(90.0f)));
/// const glm::vec3 v = g * glm::vec3(1, 0, 0);
/// std::cout << std::round(v.x) << ' ' << v.y << ' ' << v.z << '\n';
/// // → 0 1 0
/// @endcode
template <class T, glm::qualifier Q = glm::defaultp> glm::qua<T, Q> to_glm(const quaternion<T>& q) noexcept {
  glm::qua<T, Q> r;
  r.w = q.w;
  r.x = q.x;
  r.y = q.y;
  r.z = q.z;
  return r;
}

template <class T, glm::qualifier Q> vec3<T> from_glm(const glm::vec<3, T, Q>& v) noexcept { return {v.x, v.y, v.z}; }

template <class T, glm::qualifier Q = glm::defaultp> glm::vec<3, T, Q> to_glm(const vec3<T>& v) noexcept {
  return glm::vec<3, T, Q>(v.x, v.y, v.z);
}

namespace detail {
// Calls f(col, row, row, col) for every element of an N×N matrix: GLM's
// m[col][row] is quatkit's at(row, col) (both column-major; indexed, not copied).
template <int N, class F> void glm_for_each_element(F&& f) noexcept {
  for (int col = 0; col < N; ++col)
    for (int row = 0; row < N; ++row) f(col, row, static_cast<std::size_t>(row), static_cast<std::size_t>(col));
}
}  // namespace detail

/// A 3×3 matrix from GLM's: GLM's m[col][row] is quatkit's at(row, col).
template <class T, glm::qualifier Q> mat3<T> from_glm(const glm::mat<3, 3, T, Q>& m) noexcept {
  mat3<T> r;
  detail::glm_for_each_element<3>([&](int c, int w, std::size_t row, std::size_t col) { r.at(row, col) = m[c][w]; });
  return r;
}

template <class T, glm::qualifier Q> mat4<T> from_glm(const glm::mat<4, 4, T, Q>& m) noexcept {
  mat4<T> r;
  detail::glm_for_each_element<4>([&](int c, int w, std::size_t row, std::size_t col) { r.at(row, col) = m[c][w]; });
  return r;
}

template <class T, glm::qualifier Q = glm::defaultp> glm::mat<3, 3, T, Q> to_glm(const mat3<T>& m) noexcept {
  glm::mat<3, 3, T, Q> r(T(1));
  detail::glm_for_each_element<3>([&](int c, int w, std::size_t row, std::size_t col) { r[c][w] = m.at(row, col); });
  return r;
}

template <class T, glm::qualifier Q = glm::defaultp> glm::mat<4, 4, T, Q> to_glm(const mat4<T>& m) noexcept {
  glm::mat<4, 4, T, Q> r(T(1));
  detail::glm_for_each_element<4>([&](int c, int w, std::size_t row, std::size_t col) { r[c][w] = m.at(row, col); });
  return r;
}

}  // namespace quatkit
