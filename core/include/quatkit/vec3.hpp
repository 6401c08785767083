// quatkit/vec3.hpp — a plain 3-D vector of scalar T (x, y, z), right-handed.
#pragma once

#include <cmath>
#include <type_traits>

#include "detail/fast_math_guard.hpp"

namespace quatkit {

/// A 3-D vector.  Plain aggregate: `vec3<double>{1, 2, 3}` is (x, y, z).
template <class T>
struct vec3 {
  static_assert(std::is_floating_point<T>::value, "quatkit::vec3<T> needs a floating-point T");
  using value_type = T;
  T x = 0, y = 0, z = 0;

  friend constexpr bool operator==(const vec3& a, const vec3& b) noexcept {
    return a.x == b.x && a.y == b.y && a.z == b.z;
  }
  friend constexpr bool operator!=(const vec3& a, const vec3& b) noexcept { return !(a == b); }
};

using vec3f = vec3<float>;
using vec3d = vec3<double>;
static_assert(std::is_trivially_copyable<vec3d>::value, "vec3 must be trivially copyable");
static_assert(sizeof(vec3f) == 3 * sizeof(float), "vec3 must be three packed scalars");

/// Component-wise sums and differences of vectors (and, in algebra.hpp, of quaternions).
/// @code
/// const vec3d v = vec3d{1, 2, 3} + vec3d{0.5, 0.5, 0.5};
/// std::cout << v.x << ' ' << v.y << ' ' << v.z << '\n';
/// std::cout << quatd{1, 0, 0, 0} + quatd{0, 1, 0, 0} << '\n';
/// // → 1.5 2.5 3.5
/// // → [1, (1, 0, 0)]
/// @endcode
template <class T> constexpr vec3<T> operator+(const vec3<T>& a, const vec3<T>& b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
/// Component-wise differences of vectors (and, in algebra.hpp, of quaternions), and negation.
/// @code
/// const vec3d v = vec3d{1, 2, 3} - vec3d{1, 1, 1};
/// std::cout << v.x << ' ' << v.y << ' ' << v.z << '\n';
/// std::cout << -quatd{0.6, 0, 0.8, 0} << '\n';
/// // → 0 1 2
/// // → [-0.6, (-0, -0.8, -0)]
/// @endcode
template <class T> constexpr vec3<T> operator-(const vec3<T>& a, const vec3<T>& b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> constexpr vec3<T> operator-(const vec3<T>& a) noexcept { return {-a.x, -a.y, -a.z}; }
/// k·v and v·k.  The scalar is not deduced (`typename vec3<T>::value_type`): `2.0 * vec3f{...}` is a vec3f,
/// the double converted to float, never a conflict or a silent promotion.
/// @code
/// const vec3d v = 2.0 * vec3d{1, 2, 3};
/// std::cout << v.x << ' ' << v.y << ' ' << v.z << '\n';
/// // i·j = k (the Hamilton product, algebra.hpp)
/// std::cout << quatd{0, 1, 0, 0} * quatd{0, 0, 1, 0} << '\n';
/// // → 2 4 6
/// // → [0, (0, 0, 1)]
/// @endcode
template <class T> constexpr vec3<T> operator*(typename vec3<T>::value_type k, const vec3<T>& a) noexcept { return {k * a.x, k * a.y, k * a.z}; }
template <class T> constexpr vec3<T> operator*(const vec3<T>& a, typename vec3<T>::value_type k) noexcept { return {k * a.x, k * a.y, k * a.z}; }
/// v / k, component-wise (k = 0 gives IEEE infinities).
/// @code
/// const vec3d v = vec3d{1, 2, 3} / 2.0;
/// std::cout << v.x << ' ' << v.y << ' ' << v.z << '\n';
/// // → 0.5 1 1.5
/// @endcode
template <class T> constexpr vec3<T> operator/(const vec3<T>& a, typename vec3<T>::value_type k) noexcept { return {a.x / k, a.y / k, a.z / k}; }

/// Dot product a·b.
/// @code
/// std::cout << dot(vec3d{1, 2, 3}, vec3d{4, 5, 6}) << ' ' << dot(quatd{1, 2, 3, 4}, quatd{0.5, 0.5, 0.5, 0.5}) << '\n';
/// // → 32 5
/// @endcode
template <class T> constexpr T dot(const vec3<T>& a, const vec3<T>& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
/// Cross product a×b (right-handed: x × y = z).
/// @code
/// const vec3d z = cross(vec3d{1, 0, 0}, vec3d{0, 1, 0});
/// std::cout << z.x << ' ' << z.y << ' ' << z.z << '\n';
/// // → 0 0 1
/// @endcode
template <class T> constexpr vec3<T> cross(const vec3<T>& a, const vec3<T>& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// Squared length ‖a‖².
/// @code
/// std::cout << squared_norm(vec3d{1, 2, 2}) << ' ' << squared_norm(quatd{1, 2, 2, 4}) << '\n';
/// // → 9 25
/// @endcode
template <class T> constexpr T squared_norm(const vec3<T>& a) noexcept { return dot(a, a); }

/// True when every component is finite.
/// @code
/// std::cout << is_finite(vec3d{1, 2, 3}) << ' ' << is_finite(quatd{1, 0, 0, 1e308 * 10}) << '\n';
/// // → 1 0
/// @endcode
template <class T> bool is_finite(const vec3<T>& a) noexcept {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

/// Length ‖a‖, without overflow or underflow for any finite a.
/// @code
/// std::cout << norm(vec3d{3, 4, 12}) << ' ' << norm(quatd{1e300, 1e300, 0, 0}) << '\n';
/// // → 13 1.41421e+300
/// @endcode
template <class T> T norm(const vec3<T>& a) noexcept {
  const T s2 = squared_norm(a);
  if (std::isnormal(s2)) return std::sqrt(s2);
  // Zero, tiny or overflowing: rescale by the largest magnitude ourselves
  // (std::hypot(x, y, z) is not rescaled in every standard library — libc++
  // in Emscripten computes sqrt(x² + y² + z²)).
  if (!is_finite(a)) return std::sqrt(s2);  // NaN stays NaN; ±inf gives inf
  const T m = std::fmax(std::fabs(a.x), std::fmax(std::fabs(a.y), std::fabs(a.z)));
  if (m == 0) return 0;
  const vec3<T> u{a.x / m, a.y / m, a.z / m};
  return m * std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
}

/// a / ‖a‖ for any finite non-zero a, denormal or huge (rescaled by the
/// largest component first, so no precision is lost).  Precondition: a ≠ 0;
/// fallback: the zero vector is returned unchanged.  NaN/inf propagate.
/// @code
/// const vec3d n = normalized(vec3d{0, 3, 4});
/// std::cout << n.x << ' ' << n.y << ' ' << n.z << '\n';
/// std::cout << normalized(quatd{1, 0, 0, 1}) << '\n';
/// // → 0 0.6 0.8
/// // → [0.7071067811865475, (0, 0, 0.7071067811865475)]
/// @endcode
template <class T> vec3<T> normalized(const vec3<T>& a) noexcept {
  const T m = std::fmax(std::fabs(a.x), std::fmax(std::fabs(a.y), std::fabs(a.z)));
  if (!(m > 0) || !std::isfinite(m)) return m == 0 ? a : a / norm(a);
  const vec3<T> u = a / m;
  return u / std::sqrt(squared_norm(u));
}


}  // namespace quatkit
