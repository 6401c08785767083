// quatkit/batch_algebra.hpp — more kernels over contiguous arrays of
// quaternions (batch.hpp's layout, semantics and common contract): the
// conjugate, inverse and canonical form of each quaternion, the inverse
// rotation of vectors, and the angular distance of pairs.
//
// Each kernel applies its scalar function element by element with the same
// operations, so element i is bit for bit the scalar result on element i —
// including the scalar function's fallbacks (the inverse of zero is zero, a
// zero input of angular_distance counts as the identity) and its NaN
// propagation.  No unit assumption but in rotate_vectors_inverse (as
// `rotate_inverse`).  In place works where the shapes match (out == in for
// conjugate, inverse, canonical; vectors_out == vectors_in).
#pragma once

#include <cstddef>

#include "algebra.hpp"
#include "angular_distance.hpp"
#include "batch.hpp"
#include "quaternion.hpp"
#include "rotate.hpp"
#include "vec3.hpp"

namespace quatkit {

namespace detail {

/// out[i] = f(in[i]) over n quaternions in `order`, the layout resolved once
/// (the loop of every quaternion → quaternion kernel).
template <class T, class F> void map_quaternions(const T* in, T* out, std::size_t n, component_order order, F f) noexcept {
  with_layout(order, [=](auto lay) noexcept {
    using L = decltype(lay);
    for (std::size_t i = 0; i < n; ++i) L::store(out + 4 * i, f(L::load(in + 4 * i)));
  });
}

}  // namespace detail

/// out[i] = conjugate(in[i]) = [s, −v], bit-identical to `conjugate`; for
/// unit quaternions also the inverse.  4n scalars each, in `order`; out == in is allowed.
/// @code
/// const double in[8] = {0.5, 0.5, 0.5, 0.5, 1, 2, 3, 4};  // wxyz
/// double out[8];
/// conjugate(in, out, 2, component_order::wxyz);
/// for (double v : out) std::cout << v << ' ';
/// std::cout << '\n';
/// // → 0.5 -0.5 -0.5 -0.5 1 -2 -3 -4
/// @endcode
template <class T> void conjugate(const T* in, T* out, std::size_t n, component_order order) noexcept {
  detail::map_quaternions(in, out, n, order, [](const quaternion<T>& q) noexcept { return quatkit::conjugate(q); });
}

/// out[i] = inverse(in[i]) = conjugate / ‖q‖², bit-identical to `inverse`,
/// for any non-zero quaternion (its handling of tiny and huge norms
/// included); the inverse of zero is zero (its fallback), and where the true
/// inverse overflows (‖q‖ below ~1/max) the components are ±inf.  4n
/// scalars each, in `order`; out == in is allowed.
/// @code
/// const float in[4] = {0, 0, 0, 2};  // xyzw: 2 (a scaled identity)
/// float out[4];
/// inverse(in, out, 1, component_order::xyzw);
/// for (float v : out) std::cout << v << ' ';
/// std::cout << '\n';
/// // → -0 -0 -0 0.5
/// @endcode
template <class T> void inverse(const T* in, T* out, std::size_t n, component_order order) noexcept {
  detail::map_quaternions(in, out, n, order, [](const quaternion<T>& q) noexcept { return quatkit::inverse(q); });
}

/// out[i] = canonical(in[i]): the representative of {q, −q} with w > 0 (at
/// w = 0 the first non-zero of x, y, z made positive; signed zeros cleared),
/// bit-identical to `canonical`.  4n scalars each, in `order`; out == in is allowed.
/// @code
/// const double in[8] = {-0.6, 0, -0.8, 0, 0, -1, 0, 0};  // wxyz: w < 0; a 180° turn about −x
/// double out[8];
/// canonical(in, out, 2, component_order::wxyz);
/// for (double v : out) std::cout << v << ' ';
/// std::cout << '\n';
/// // → 0.6 0 0.8 0 0 1 0 0
/// @endcode
template <class T> void canonical(const T* in, T* out, std::size_t n, component_order order) noexcept {
  detail::map_quaternions(in, out, n, order, [](const quaternion<T>& q) noexcept { return quatkit::canonical(q); });
}

/// The inverse rotation of n vectors by one quaternion: vectors_out[i] =
/// rotate_inverse(q, vectors_in[i]) = q⁻¹ v q, bit-identical to
/// `rotate_inverse` (the fast form of `rotate` by conjugate(q)).  Assumes
/// ‖q‖ = 1.  Arrays: 3n scalars each; vectors_out == vectors_in is allowed.
/// @code
/// const quatd q = from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0));
/// const double in[6] = {0, 1, 0, 2, 0, 0};
/// double out[6];
/// rotate_vectors_inverse(q, in, out, 2);
/// for (double v : out) std::cout << std::round(v) << ' ';
/// std::cout << '\n';
/// // → 1 0 0 0 -2 0
/// @endcode
template <class T>
void rotate_vectors_inverse(const quaternion<T>& q, const T* vectors_in, T* vectors_out, std::size_t n) noexcept {
  rotate_vectors(quatkit::conjugate(q), vectors_in, vectors_out, n);  // rotate_inverse(q, v) is rotate(conjugate(q), v)
}

/// Vector i by the inverse of quaternion i: vectors_out[i] =
/// rotate_inverse(quats[i], vectors_in[i]), bit-identical to
/// `rotate_inverse`.  Assumes unit quaternions.  quats: 4n scalars in
/// `order`; vectors: 3n scalars each.  vectors_out == vectors_in is allowed;
/// vectors_out must not overlap quats.
/// @code
/// const double quats[4] = {0, 0, 1, 0};  // xyzw: 180° about z
/// const double in[3] = {1, 2, 3};
/// double out[3];
/// rotate_vectors_inverse(quats, in, out, 1, component_order::xyzw);
/// for (double v : out) std::cout << v << ' ';
/// std::cout << '\n';
/// // → -1 -2 3
/// @endcode
template <class T>
void rotate_vectors_inverse(const T* quats, const T* vectors_in, T* vectors_out, std::size_t n, component_order order) noexcept {
  detail::rotate_each(quats, vectors_in, vectors_out, n, order,
                      [](const quaternion<T>& q, const vec3<T>& v) noexcept { return quatkit::rotate_inverse(q, v); });
}

/// out[i] = angular_distance(a[i], b[i]): the angle in [0, π] of the
/// rotation from orientation a[i] to b[i] (4·atan2(‖p − r‖, ‖p + r‖) of the
/// normalized pair on one hemisphere), bit-identical to `angular_distance`;
/// any norms (a zero quaternion counts as the identity, its fallback).
/// a, b: 4n scalars each in `order`; out: n scalars, which must not overlap a or b.
/// @code
/// const quatd b = from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0));
/// const double a4[8] = {1, 0, 0, 0, 1, 0, 0, 0}, b4[8] = {b.w, b.x, b.y, b.z, -b.w, -b.x, -b.y, -b.z};
/// double out[2];
/// angular_distance_pairs(a4, b4, out, 2, component_order::wxyz);  // b and −b: the same rotation
/// std::cout << degrees_from_radians(out[0]) << ' ' << degrees_from_radians(out[1]) << '\n';
/// // → 90 90
/// @endcode
template <class T> void angular_distance_pairs(const T* a, const T* b, T* out, std::size_t n, component_order order) noexcept {
  detail::with_layout(order, [=](auto lay) noexcept {
    using L = decltype(lay);
    for (std::size_t i = 0; i < n; ++i) out[i] = quatkit::angular_distance(L::load(a + 4 * i), L::load(b + 4 * i));
  });
}

}  // namespace quatkit
