// quatkit/interop/eigen.hpp — quatkit's values to and from Eigen's (3.3 or
// later): Eigen::Quaternion, 3-vectors, 3×3 rotation and 4×4 homogeneous
// matrices.  Header-only; not included by <quatkit/quatkit.hpp>, so the core
// never needs Eigen.  Include it where you already include Eigen.
//
// The trap it removes: Eigen::Quaternion's constructor takes (w, x, y, z),
// but its storage and `coeffs()` are (x, y, z, w), so
// `quatd{c[0], c[1], c[2], c[3]}` from `q.coeffs()` compiles and is another
// rotation.  These functions read and write every component by name
// (q.w(), m(row, col)), never by position, so neither storage order nor a
// row-major Eigen matrix can swap anything.
//
// The conventions agree, so no value changes on the way: Hamilton product,
// active rotations of column vectors (Eigen's `q * v` is quatkit's
// `rotate(q, v)`, `q.toRotationMatrix()` is `to_mat3(q)`), radians.
// tests/core/test_interop_eigen.cpp checks this against Eigen itself.
#pragma once

#include <cstddef>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "../matrix.hpp"
#include "../quaternion.hpp"
#include "../vec3.hpp"

namespace quatkit {

/// The quaternion of an Eigen quaternion (also an Eigen::Map of one), component by name.
/// @code
/// // Eigen's constructor takes w first, its coeffs() store w last: from_eigen reads by name
/// const Eigen::Quaterniond e(Eigen::AngleAxisd(radians_from_degrees(90.0), Eigen::Vector3d::UnitZ()));
/// std::cout << from_eigen(e) << '\n';
/// // → [0.7071067811865476, (0, 0, 0.7071067811865475)]
/// @endcode
template <class Derived>
quaternion<typename Derived::Scalar> from_eigen(const Eigen::QuaternionBase<Derived>& q) noexcept {
  return quaternion<typename Derived::Scalar>::from_wxyz(q.w(), q.x(), q.y(), q.z());
}

/// The Eigen quaternion of q (Eigen's constructor is w first; its storage is w last).
/// @code
/// const Eigen::Quaterniond e = to_eigen(from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0)));
/// const Eigen::Vector3d v = e * Eigen::Vector3d::UnitX();
/// std::cout << std::round(v.x()) << ' ' << v.y() << ' ' << v.z() << ' ' << e.coeffs()[3] << '\n';
/// // → 0 1 0 0.707107
/// @endcode
template <class T> Eigen::Quaternion<T> to_eigen(const quaternion<T>& q) noexcept {
  return Eigen::Quaternion<T>(q.w, q.x, q.y, q.z);
}

/// A 3-vector from Eigen's fixed-size column vector.
template <class T, int Options> vec3<T> from_eigen(const Eigen::Matrix<T, 3, 1, Options, 3, 1>& v) noexcept {
  return {v(0), v(1), v(2)};
}

template <class T> Eigen::Matrix<T, 3, 1> to_eigen(const vec3<T>& v) noexcept { return Eigen::Matrix<T, 3, 1>(v.x, v.y, v.z); }

namespace detail {
// Calls f(row, col) for every element of an N×N matrix: element (row, col)
// maps to element (row, col), whatever either side's storage order.
template <int N, class F> void eigen_for_each_element(F&& f) noexcept {
  for (Eigen::Index row = 0; row < N; ++row)
    for (Eigen::Index col = 0; col < N; ++col) f(row, col, static_cast<std::size_t>(row), static_cast<std::size_t>(col));
}
}  // namespace detail

/// A 3×3 matrix from Eigen's, element (row, col) to element (row, col):
/// either storage order of the Eigen matrix gives the same matrix.
template <class T, int Options> mat3<T> from_eigen(const Eigen::Matrix<T, 3, 3, Options, 3, 3>& m) noexcept {
  mat3<T> r;
  detail::eigen_for_each_element<3>([&](Eigen::Index i, Eigen::Index j, std::size_t row, std::size_t col) { r.at(row, col) = m(i, j); });
  return r;
}

/// A 4×4 homogeneous matrix from Eigen's (e.g. `Eigen::Isometry3d::matrix()`), element by element.
template <class T, int Options> mat4<T> from_eigen(const Eigen::Matrix<T, 4, 4, Options, 4, 4>& m) noexcept {
  mat4<T> r;
  detail::eigen_for_each_element<4>([&](Eigen::Index i, Eigen::Index j, std::size_t row, std::size_t col) { r.at(row, col) = m(i, j); });
  return r;
}

/// Eigen's (column-major) 3×3 matrix of a quatkit matrix, element by element.
template <class T> Eigen::Matrix<T, 3, 3> to_eigen(const mat3<T>& m) noexcept {
  Eigen::Matrix<T, 3, 3> r;
  detail::eigen_for_each_element<3>([&](Eigen::Index i, Eigen::Index j, std::size_t row, std::size_t col) { r(i, j) = m.at(row, col); });
  return r;
}

/// Eigen's (column-major) 4×4 matrix of a quatkit homogeneous matrix, element by element.
template <class T> Eigen::Matrix<T, 4, 4> to_eigen(const mat4<T>& m) noexcept {
  Eigen::Matrix<T, 4, 4> r;
  detail::eigen_for_each_element<4>([&](Eigen::Index i, Eigen::Index j, std::size_t row, std::size_t col) { r(i, j) = m.at(row, col); });
  return r;
}

}  // namespace quatkit
