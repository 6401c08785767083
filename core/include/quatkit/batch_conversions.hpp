// quatkit/batch_conversions.hpp — kernels converting arrays of rotations
// between quaternions and the other representations: 3×3 matrices, Euler
// angles in any of the 24 conventions, and rotation vectors (batch.hpp's
// layout, semantics and common contract).
//
// Layouts.  Quaternions: 4 scalars each in the run-time `component_order`.
// Matrices: 9 scalars each, column-major as in batch.hpp's to_mat3 (m[3] is
// row 0, column 1; what `uniformMatrix3fv`, gl-matrix and three.js's
// `elements` store).  Euler angles: 3 scalars each, radians, angle k about
// axis letter k of the convention.  Rotation vectors: 3 scalars each (x y z),
// radians.
//
// Each kernel applies its scalar function element by element with the same
// operations, so element i is bit for bit the scalar result on element i,
// with the scalar function's preconditions, fallbacks and accuracy: from_mat3
// checks nothing (scaled matrices give their rotation, others a finite unit
// quaternion, the zero matrix the identity: use `try_from_mat3` per element
// to judge a matrix), to_euler sets the third angle to zero at gimbal lock,
// an invalid `euler_convention` gives the identity (from_euler) or zero
// angles (to_euler).  Inputs and outputs have different shapes: an output
// must not overlap an input.
#pragma once

#include <array>
#include <cstddef>

#include "batch.hpp"
#include "euler.hpp"
#include "from_matrix.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "rotation_vector.hpp"
#include "vec3.hpp"

namespace quatkit {

/// The quaternion of each rotation matrix: quats_out[i] = from_mat3(M_i)
/// with M_i = mats[9i .. 9i + 9) column-major, bit-identical to `from_mat3`
/// (Shepperd/Markley's largest-of-four, canonical w ≥ 0, exact at 180°,
/// unchecked).  mats: 9n scalars; quats_out: 4n scalars in `order`.
/// @code
/// const double mats[9] = {0, 1, 0, -1, 0, 0, 0, 0, 1};  // column-major: a quarter turn about z
/// double quats[4];
/// from_mat3(mats, quats, 1, component_order::xyzw);
/// for (double v : quats) std::cout << v << ' ';
/// std::cout << '\n';
/// // → 0 0 0.707107 0.707107
/// @endcode
template <class T> void from_mat3(const T* mats, T* quats_out, std::size_t n, component_order order) noexcept {
  detail::with_layout(order, [=](auto lay) noexcept {
    using L = decltype(lay);
    for (std::size_t i = 0; i < n; ++i) {
      mat3<T> m;
      for (std::size_t k = 0; k < 9; ++k) m.m[k] = mats[9 * i + k];
      L::store(quats_out + 4 * i, quatkit::from_mat3(m));
    }
  });
}

/// The quaternion of each triple of Euler angles: quats_out[i] =
/// from_euler({a, b, c}, conv) with (a, b, c) = angles[3i .. 3i + 3),
/// bit-identical to `from_euler` (extrinsic "xyz" … intrinsic "ZYZ", not
/// canonicalized).  angles: 3n scalars, radians; quats_out: 4n scalars in `order`.
/// @code
/// const double angles[3] = {radians_from_degrees(90.0), 0, 0};  // extrinsic x, y, z: 90° about x
/// double quats[4];
/// from_euler(angles, euler_convention::parse("xyz"), quats, 1, component_order::wxyz);
/// for (double v : quats) std::cout << v << ' ';
/// std::cout << '\n';
/// // → 0.707107 0.707107 0 0
/// @endcode
template <class T>
void from_euler(const T* angles, euler_convention conv, T* quats_out, std::size_t n, component_order order) noexcept {
  detail::with_layout(order, [=](auto lay) noexcept {
    using L = decltype(lay);
    for (std::size_t i = 0; i < n; ++i) {
      const std::array<T, 3> a{angles[3 * i], angles[3 * i + 1], angles[3 * i + 2]};
      L::store(quats_out + 4 * i, quatkit::from_euler(a, conv));
    }
  });
}

/// The Euler angles of each quaternion: angles_out[3i .. 3i + 3) =
/// to_euler(quats[i], conv).angles, bit-identical to `to_euler` (scipy's
/// ranges; any non-zero norm; q and −q give the same angles; at gimbal lock
/// the third angle is zero).  The gimbal-lock flag is not stored: where it
/// matters, call `to_euler` on that element.  quats: 4n scalars in `order`;
/// angles_out: 3n scalars, radians.
/// @code
/// const double quats[8] = {1, 0, 0, 0, 0.5, 0.5, 0.5, 0.5};  // wxyz: identity; 120° about (1, 1, 1)
/// double angles[6];
/// to_euler(quats, euler_convention::parse("ZYX"), angles, 2, component_order::wxyz);
/// for (double v : angles) std::cout << degrees_from_radians(v) << ' ';
/// std::cout << '\n';
/// // → 0 0 0 90 0 90
/// @endcode
template <class T>
void to_euler(const T* quats, euler_convention conv, T* angles_out, std::size_t n, component_order order) noexcept {
  detail::with_layout(order, [=](auto lay) noexcept {
    using L = decltype(lay);
    for (std::size_t i = 0; i < n; ++i) {
      const std::array<T, 3> a = quatkit::to_euler(L::load(quats + 4 * i), conv).angles;
      for (std::size_t k = 0; k < 3; ++k) angles_out[3 * i + k] = a[k];
    }
  });
}

/// The quaternion of each rotation vector: quats_out[i] =
/// from_rotation_vector(vectors[i]) (θ = ‖r‖ about r/‖r‖), bit-identical to
/// `from_rotation_vector`.  vectors: 3n scalars (x y z, radians); quats_out: 4n scalars in `order`.
/// @code
/// const double r[3] = {0, radians_from_degrees(90.0), 0};
/// double q[4];
/// from_rotation_vector(r, q, 1, component_order::xyzw);
/// for (double v : q) std::cout << v << ' ';
/// std::cout << '\n';
/// // → 0 0.707107 0 0.707107
/// @endcode
template <class T> void from_rotation_vector(const T* vectors, T* quats_out, std::size_t n, component_order order) noexcept {
  detail::with_layout(order, [=](auto lay) noexcept {
    using L = decltype(lay);
    for (std::size_t i = 0; i < n; ++i) L::store(quats_out + 4 * i, quatkit::from_rotation_vector(detail::load_vec3(vectors + 3 * i)));
  });
}

/// The rotation vector of each quaternion: vectors_out[i] =
/// to_rotation_vector(quats[i]) (the canonical one, ‖r‖ = θ ∈ [0, π]; any
/// non-zero norm; zero gives r = 0), bit-identical to `to_rotation_vector`.
/// quats: 4n scalars in `order`; vectors_out: 3n scalars (x y z, radians).
/// @code
/// const quatd q = from_axis_angle(vec3d{0, 1, 0}, 0.5);
/// const double quats[8] = {q.w, q.x, q.y, q.z, -q.w, -q.x, -q.y, -q.z};
/// double r[6];
/// to_rotation_vector(quats, r, 2, component_order::wxyz);  // q and −q: the same vector
/// for (double v : r) std::cout << v << ' ';
/// std::cout << '\n';
/// // → 0 0.5 0 0 0.5 0
/// @endcode
template <class T> void to_rotation_vector(const T* quats, T* vectors_out, std::size_t n, component_order order) noexcept {
  detail::with_layout(order, [=](auto lay) noexcept {
    using L = decltype(lay);
    for (std::size_t i = 0; i < n; ++i) detail::store_vec3(vectors_out + 3 * i, quatkit::to_rotation_vector(L::load(quats + 4 * i)));
  });
}

}  // namespace quatkit
