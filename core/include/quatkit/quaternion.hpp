// quatkit/quaternion.hpp — the quaternion value type, written as on the
// reference sheet: q = [s, (x, y, z)] = [s, v], with s the scalar part.
//
// Storage order is scalar first: members w (= s), x, y, z, in that order.
// gl-matrix, three.js, glTF and GLM's storage put the scalar last (x, y, z, w);
// use the named factories `from_wxyz` / `from_xyzw` and `to_wxyz` / `to_xyzw`
// so the order is always written at the call site.
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

#include "vec3.hpp"

namespace quatkit {

/// A quaternion w + xi + yj + zk (Hamilton's convention: i² = j² = k² = ijk = −1).
/// A default-constructed quaternion is the identity [1, (0, 0, 0)], never
/// uninitialized.  Aggregate initialization follows storage order (w, x, y, z),
/// but prefer the named factories below.
template <class T>
struct quaternion {
  static_assert(std::is_floating_point<T>::value, "quatkit::quaternion<T> needs a floating-point T");
  using value_type = T;
  T w = 1, x = 0, y = 0, z = 0;

  /// [w, (x, y, z)] from components given scalar first.
  /// @code
  /// std::cout << quatd::from_wxyz(0.5, 0.5, 0.5, 0.5) << '\n';
  /// // → [0.5, (0.5, 0.5, 0.5)]
  /// @endcode
  static constexpr quaternion from_wxyz(T w, T x, T y, T z) noexcept { return {w, x, y, z}; }
  /// From components given scalar last, as gl-matrix, three.js and glTF store them.
  /// @code
  /// // glTF, three.js and Eigen's coeffs() store the scalar last
  /// std::cout << quatd::from_xyzw({0, 0, 0.6, 0.8}) << '\n';
  /// // → [0.8, (0, 0, 0.6)]
  /// @endcode
  static constexpr quaternion from_xyzw(T x, T y, T z, T w) noexcept { return {w, x, y, z}; }
  static constexpr quaternion from_wxyz(const std::array<T, 4>& a) noexcept { return {a[0], a[1], a[2], a[3]}; }
  static constexpr quaternion from_xyzw(const std::array<T, 4>& a) noexcept { return {a[3], a[0], a[1], a[2]}; }
  /// [s, v]: the sheet's notation, scalar part and vector part.
  /// @code
  /// std::cout << quatd::from_scalar_vector(0.8, vec3d{0, 0.6, 0}) << '\n';
  /// // → [0.8, (0, 0.6, 0)]
  /// @endcode
  static constexpr quaternion from_scalar_vector(T s, const vec3<T>& v) noexcept { return {s, v.x, v.y, v.z}; }
  /// The pure quaternion [0, v] that stands for the vector v in q v q⁻¹.
  /// @code
  /// std::cout << quatd::pure(vec3d{1, 2, 3}) << '\n';
  /// // → [0, (1, 2, 3)]
  /// @endcode
  static constexpr quaternion pure(const vec3<T>& v) noexcept { return {0, v.x, v.y, v.z}; }
  /// The identity [1, (0, 0, 0)]: the rotation that does nothing.
  /// @code
  /// std::cout << quatd::identity() << '\n';
  /// // → [1, (0, 0, 0)]
  /// @endcode
  static constexpr quaternion identity() noexcept { return {1, 0, 0, 0}; }
  /// The zero quaternion [0, (0, 0, 0)] (not a rotation).
  /// @code
  /// std::cout << quatd::zero() << ' ' << try_normalized(quatd::zero()).has_value() << '\n';
  /// // → [0, (0, 0, 0)] 0
  /// @endcode
  static constexpr quaternion zero() noexcept { return {0, 0, 0, 0}; }

  /// The scalar part s (= w).
  /// @code
  /// std::cout << quatd{0.8, 0, 0.6, 0}.scalar() << '\n';
  /// // → 0.8
  /// @endcode
  constexpr T scalar() const noexcept { return w; }
  /// The vector part v = (x, y, z).
  /// @code
  /// const vec3d v = quatd{0.8, 0, 0.6, 0}.vector();
  /// std::cout << v.x << ' ' << v.y << ' ' << v.z << '\n';
  /// // → 0 0.6 0
  /// @endcode
  constexpr vec3<T> vector() const noexcept { return {x, y, z}; }
  /// Components scalar first: {w, x, y, z}.
  /// @code
  /// for (double c : quatd{0.8, 0, 0, 0.6}.to_wxyz()) std::cout << c << ' ';
  /// std::cout << '\n';
  /// // → 0.8 0 0 0.6
  /// @endcode
  constexpr std::array<T, 4> to_wxyz() const noexcept { return {w, x, y, z}; }
  /// Components scalar last: {x, y, z, w}.
  /// @code
  /// for (double c : quatd{0.8, 0, 0, 0.6}.to_xyzw()) std::cout << c << ' ';
  /// std::cout << '\n';
  /// // → 0 0 0.6 0.8
  /// @endcode
  constexpr std::array<T, 4> to_xyzw() const noexcept { return {x, y, z, w}; }

  /// Exact, component-wise equality (so q == −q is false, and NaN != NaN).
  /// For "same rotation" use `same_rotation`; for tolerances `approx_equal`.
  friend constexpr bool operator==(const quaternion& a, const quaternion& b) noexcept {
    return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z;
  }
  friend constexpr bool operator!=(const quaternion& a, const quaternion& b) noexcept { return !(a == b); }
};

using quatf = quaternion<float>;
using quatd = quaternion<double>;
static_assert(std::is_trivially_copyable<quatd>::value, "quaternion must be trivially copyable");
static_assert(sizeof(quatf) == 4 * sizeof(float), "quaternion must be four packed scalars");
static_assert(std::is_standard_layout<quatd>::value, "quaternion must be standard layout (w, x, y, z)");

/// True when every component is finite (no NaN, no infinity).
template <class T> bool is_finite(const quaternion<T>& q) noexcept {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

}  // namespace quatkit
