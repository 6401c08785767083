// quatkit/rigid_batch.hpp — kernels over contiguous arrays of poses and
// points: what the WebAssembly package runs on typed arrays, and what the
// benchmarks time against Eigen's Isometry3 and a GLM mat4 loop.
//
// Layout.  Points are interleaved (x, y, z), 3n scalars.  A pose occupies 7
// scalars: its quaternion in the array's `component_order` (batch.hpp; xyzw
// for three.js / glTF / gl-matrix, wxyz for quatkit's own), then the
// translation (tx, ty, tz).  Pose i is [7i, 7i + 7).
//
// Contract (as batch.hpp's): n = 0 is a no-op and every pointer may then be
// nullptr; pointers need only T's alignment; an output may be exactly the
// input of the same shape (in place); noexcept, no allocation; unit rotations
// are assumed (the kernels are the unchecked forms); NaN/inf propagate; an
// out-of-range `component_order` leaves the outputs untouched.
#pragma once

#include <cstddef>

#include "batch.hpp"
#include "matrix.hpp"
#include "pose.hpp"
#include "to_matrix.hpp"
#include "vec3.hpp"

namespace quatkit {

namespace detail {
template <class L, class T> pose<T> load_pose(const T* p) noexcept {
  return {L::load(p), {p[4], p[5], p[6]}};
}
template <class L, class T> void store_pose(T* p, const pose<T>& v) noexcept {
  L::store(p, v.rotation);
  p[4] = v.translation.x;
  p[5] = v.translation.y;
  p[6] = v.translation.z;
}
}  // namespace detail

/// out[i] = R points[i] + t for one pose, through its 3×3 matrix (to_mat3:
/// 9 multiplies and 9 adds per point, the same work as an Isometry3 or a
/// mat4 loop).  Equal to `transform_point(p, x)` to a few ulp (not bit for
/// bit: the matrix and the quaternion sandwich round differently).
/// points_out == points_in is allowed.
/// @code
/// const posed p{from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0)), vec3d{10, 0, 0}};
/// const double in[6] = {1, 0, 0, 0, 1, 0};
/// double out[6];
/// transform_points(p, in, out, 2);
/// for (double v : out) std::cout << std::round(v) << ' ';
/// std::cout << '\n';
/// // → 10 1 0 9 0 0
/// @endcode
template <class T>
void transform_points(const pose<T>& p, const T* points_in, T* points_out, std::size_t n) noexcept {
  const mat3<T> r = to_mat3(p.rotation);
  const T m0 = r.m[0], m1 = r.m[1], m2 = r.m[2], m3 = r.m[3], m4 = r.m[4], m5 = r.m[5], m6 = r.m[6], m7 = r.m[7], m8 = r.m[8];
  const T tx = p.translation.x, ty = p.translation.y, tz = p.translation.z;
  for (std::size_t i = 0; i < n; ++i) {
    const T x = points_in[3 * i], y = points_in[3 * i + 1], z = points_in[3 * i + 2];
    points_out[3 * i] = m0 * x + m3 * y + m6 * z + tx;
    points_out[3 * i + 1] = m1 * x + m4 * y + m7 * z + ty;
    points_out[3 * i + 2] = m2 * x + m5 * y + m8 * z + tz;
  }
}

/// out[i] = transform_point(poses[i], points_in[i]), bit for bit (the
/// quaternion form of rotate.hpp).  poses: 7n scalars in `order`;
/// points_out == points_in is allowed, points_out must not overlap poses.
/// @code
/// // two poses, each 7 numbers: the quaternion (here wxyz), then the translation
/// const double poses[14] = {1, 0, 0, 0, 1, 2, 3,  0, 0, 0, 1, 0, 0, 0};
/// const double in[6] = {1, 0, 0, 1, 0, 0};
/// double out[6];
/// transform_points_each(poses, component_order::wxyz, in, out, 2);
/// for (double v : out) std::cout << v << ' ';
/// std::cout << '\n';
/// // → 2 2 3 -1 0 0
/// @endcode
template <class T>
void transform_points_each(const T* poses, component_order order, const T* points_in, T* points_out, std::size_t n) noexcept {
  detail::with_layout(order, [&](auto layout) {
    using L = decltype(layout);
    for (std::size_t i = 0; i < n; ++i) {
      const pose<T> p = detail::load_pose<L>(poses + 7 * i);
      detail::store_vec3(points_out + 3 * i, transform_point(p, detail::load_vec3(points_in + 3 * i)));
    }
  });
}

/// out[i] = a[i] * b[i] (b[i] first, then a[i]), bit for bit as pose's
/// operator*.  7n scalars each, all in `order`; out may be a, b or both.
/// @code
/// // a translation by (1, 0, 0) after a half turn about z: out = a * b, b first
/// const double a[7] = {1, 0, 0, 0, 1, 0, 0}, b[7] = {0, 0, 0, 1, 0, 0, 0};
/// double out[7];
/// compose_pairs(a, b, out, 1, component_order::wxyz);
/// for (double v : out) std::cout << v << ' ';
/// std::cout << '\n';
/// // → 0 0 0 1 1 0 0
/// @endcode
template <class T>
void compose_pairs(const T* a, const T* b, T* out, std::size_t n, component_order order) noexcept {
  detail::with_layout(order, [&](auto layout) {
    using L = decltype(layout);
    for (std::size_t i = 0; i < n; ++i) {
      const pose<T> pa = detail::load_pose<L>(a + 7 * i), pb = detail::load_pose<L>(b + 7 * i);
      detail::store_pose<L>(out + 7 * i, pa * pb);
    }
  });
}

}  // namespace quatkit
