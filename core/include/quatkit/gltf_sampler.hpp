// quatkit/gltf_sampler.hpp — glTF 2.0 animation samplers for the `rotation`
// path, exactly as the specification defines them, read from the accessor
// data as glTF stores it (no copy).
//
// glTF 2.0 Specification, Appendix C "Animation Sampler Interpolation Modes"
// (https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html#appendix-c-interpolation).
// With keyframes k (times t_k strictly increasing), the requested time t_c in
// t_k < t_c < t_{k+1}, t_d = t_{k+1} − t_k and t = (t_c − t_k)/t_d:
//   STEP:        v_t = v_k
//   LINEAR (rotation: spherical linear interpolation), a = arccos|v_k·v_{k+1}|,
//                s = sign(v_k·v_{k+1}):
//                v_t = sin(a(1 − t))/sin(a) · v_k + s · sin(a t)/sin(a) · v_{k+1}
//   CUBICSPLINE: v_t = (2t³ − 3t² + 1) v_k + t_d (t³ − 2t² + t) b_k
//                      + (−2t³ + 3t²) v_{k+1} + t_d (t³ − t²) a_{k+1},
//                then normalized (the spec: the interpolated quaternion MUST be
//                normalized), with a_k, v_k, b_k the in-tangent, value and
//                out-tangent of keyframe k.
// "When the current (requested) timestamp exists in the animation data, its
// associated property value is used as-is."
//
// Layout (the accessor's floats, as glTF stores them): `input` holds the n
// times; `output` holds, per keyframe, the quaternion as x, y, z, w (4
// scalars) for STEP and LINEAR, and the triplet in-tangent, value,
// out-tangent (12 scalars: a_k.xyzw, v_k.xyzw, b_k.xyzw) for CUBICSPLINE.
// Normalized-integer rotation accessors (BYTE/SHORT) are not read here:
// convert them to float first.
#pragma once

#include <cmath>
#include <cstddef>

#include "algebra.hpp"
#include "keyframe_track.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "slerp.hpp"

namespace quatkit {

/// The glTF 2.0 `animation.sampler.interpolation` modes.
enum class gltf_interpolation {
  step,          ///< "STEP": the value of the keyframe at or before t_c
  linear,        ///< "LINEAR": for rotations, slerp on the shortest arc
  cubic_spline,  ///< "CUBICSPLINE": cubic Hermite with tangents scaled by t_d, normalized
};

/// A view of a glTF rotation sampler: `count` times in `input` and the
/// accessor scalars in `output` (4·count for STEP/LINEAR, 12·count for
/// CUBICSPLINE, x y z w order).  Built checked by
/// `try_make_gltf_rotation_sampler`; the arrays must outlive the view.
template <class T>
struct gltf_rotation_sampler {
  const T* input = nullptr;
  const T* output = nullptr;
  std::size_t count = 0;
  gltf_interpolation interpolation = gltf_interpolation::linear;
};

/// The number of output scalars per keyframe: 4, or 12 for CUBICSPLINE.
/// @code
/// std::cout << gltf_output_stride(gltf_interpolation::linear) << ' ' << gltf_output_stride(gltf_interpolation::cubic_spline) << '\n';
/// // → 4 12
/// @endcode
constexpr std::size_t gltf_output_stride(gltf_interpolation mode) noexcept {
  return mode == gltf_interpolation::cubic_spline ? 12 : 4;
}

namespace detail {

template <class T> quaternion<T> gltf_quat(const T* p) noexcept { return quaternion<T>::from_xyzw(p[0], p[1], p[2], p[3]); }

/// The stored value v_k of keyframe k.
template <class T> quaternion<T> gltf_value(const gltf_rotation_sampler<T>& s, std::size_t k) noexcept {
  return s.interpolation == gltf_interpolation::cubic_spline ? gltf_quat(s.output + 12 * k + 4) : gltf_quat(s.output + 4 * k);
}

/// The spec's cubic Hermite, unnormalized, at t ∈ [0, 1] of segment k.
template <class T> quaternion<T> gltf_hermite(const gltf_rotation_sampler<T>& s, std::size_t k, T t, T td) noexcept {
  const T t2 = t * t, t3 = t2 * t;
  const quaternion<T> vk = gltf_quat(s.output + 12 * k + 4), bk = gltf_quat(s.output + 12 * k + 8);
  const quaternion<T> vk1 = gltf_quat(s.output + 12 * (k + 1) + 4), ak1 = gltf_quat(s.output + 12 * (k + 1));
  return (2 * t3 - 3 * t2 + 1) * vk + (td * (t3 - 2 * t2 + t)) * bk + (-2 * t3 + 3 * t2) * vk1 + (td * (t3 - t2)) * ak1;
}

}  // namespace detail

/// A checked glTF rotation sampler over the accessor data (no copy).
/// `output_count` is the number of scalars in `output` (the accessor's
/// count × 4).  Errors (error::position is the offending keyframe):
/// errc::empty_input for no keyframe or a null array; errc::invalid_argument
/// for a CUBICSPLINE sampler with one keyframe (the spec requires two),
/// `output_count` ≠ stride × count, times not strictly increasing (the spec:
/// input MUST be strictly increasing), or a value (not a tangent) whose norm
/// differs from 1 by more than `unit_tolerance`; errc::non_finite for a
/// NaN/infinite time or output scalar; errc::zero_norm for a zero value.  O(N).
/// @code
/// // the accessors of a glTF rotation channel: times, then x y z w per key
/// const float input[2] = {0, 1};
/// const float output[8] = {0, 0, 0, 1, 0, 0, 0.7071068f, 0.7071068f};
/// const auto s = try_make_gltf_rotation_sampler(input, 2, output, 8, gltf_interpolation::linear);
/// std::cout << s.has_value() << ' ' << s.value().count << '\n';
/// // → 1 2
/// @endcode
template <class T>
result<gltf_rotation_sampler<T>> try_make_gltf_rotation_sampler(const T* input, std::size_t count, const T* output,
                                                                std::size_t output_count, gltf_interpolation mode,
                                                                T unit_tolerance = keyframe_unit_tolerance<T>()) noexcept {
  static constexpr const char* time_messages[3] = {
      "gltf_rotation_sampler: a time in `input` is NaN or infinite",
      "gltf_rotation_sampler: `input` has a duplicate time (glTF requires strictly increasing times)",
      "gltf_rotation_sampler: `input` is not increasing (glTF requires strictly increasing times)"};
  if (count == 0 || input == nullptr || output == nullptr) return error{errc::empty_input, "gltf_rotation_sampler: no keyframes"};
  if (mode == gltf_interpolation::cubic_spline && count < 2)
    return error{errc::invalid_argument, "gltf_rotation_sampler: CUBICSPLINE needs at least two keyframes"};
  if (output_count != gltf_output_stride(mode) * count)
    return error{errc::invalid_argument,
                 mode == gltf_interpolation::cubic_spline
                     ? "gltf_rotation_sampler: `output` must hold 12 scalars per time (in-tangent, value, out-tangent; x y z w)"
                     : "gltf_rotation_sampler: `output` must hold 4 scalars (x y z w) per time in `input`"};
  const result<std::size_t> t = detail::check_times(time_messages, input, count);
  if (!t) return t.error();
  for (std::size_t i = 0; i < output_count; ++i)
    if (!std::isfinite(output[i]))
      return error{errc::non_finite, "gltf_rotation_sampler: an `output` scalar is NaN or infinite", i / gltf_output_stride(mode)};
  const gltf_rotation_sampler<T> s{input, output, count, mode};
  for (std::size_t k = 0; k < count; ++k) {
    const quaternion<T> v = detail::gltf_value(s, k);
    if (detail::slerp_is_zero(v)) return error{errc::zero_norm, "gltf_rotation_sampler: a keyframe value is the zero quaternion", k};
    if (!(std::fabs(norm(v) - T(1)) <= unit_tolerance))
      return error{errc::invalid_argument, "gltf_rotation_sampler: a keyframe value is not a unit quaternion", k};
  }
  return s;
}

/// The sampler's rotation at time t_c, per the spec's formula for its mode
/// (see the top of this file).  At a keyframe time, and clamped outside
/// [t_0, t_{n−1}] (glTF assets hold their first and last values), the
/// keyframe's value is returned as stored (normalized for CUBICSPLINE, as the
/// spec requires of that mode's result).  LINEAR is quatkit's `slerp` on the
/// shortest arc (the spec's formula, which it equals for unit keys, without
/// its 0/0 at a = 0 and its undefined sign s at v_k·v_{k+1} = 0); its result
/// is unit.  CUBICSPLINE returns the normalized Hermite value.  One keyframe:
/// its value at every time.  O(log N).  A NaN t gives NaN.
/// Precondition: a valid sampler.  Fallbacks: an empty sampler gives the
/// identity; a CUBICSPLINE value that comes out exactly zero (only for keys
/// the spec tells exporters not to write, v_k = −v_{k+1} with such tangents)
/// gives the identity, as `normalized`; one that overflows (tangents times
/// a huge t_d) gives the LINEAR value.
/// @code
/// const float input[2] = {0, 1};
/// const float output[8] = {0, 0, 0, 1, 0, 0, 0.7071068f, 0.7071068f};
/// const gltf_rotation_sampler<float> s = try_make_gltf_rotation_sampler(input, 2, output, 8, gltf_interpolation::step).value();
/// std::cout << gltf_sample(s, 0.9f) << ' ' << gltf_sample(s, 1.0f) << '\n';
/// // → [1, (0, 0, 0)] [0.7071068, (0, 0, 0.7071068)]
/// @endcode
template <class T> quaternion<T> gltf_sample(const gltf_rotation_sampler<T>& s, T t) noexcept {
  if (s.count == 0) return quaternion<T>::identity();
  const std::size_t last = s.count - 1;
  const auto as_stored = [&s](std::size_t k) noexcept {
    const quaternion<T> v = detail::gltf_value(s, k);
    return s.interpolation == gltf_interpolation::cubic_spline ? normalized(v) : v;
  };
  if (std::isnan(t)) return {t, t, t, t};
  if (s.count == 1 || t <= s.input[0]) return as_stored(0);
  if (t >= s.input[last]) return as_stored(last);
  const std::size_t k = detail::keyframe_segment_search(s.input, s.count, t);
  if (t == s.input[k]) return as_stored(k);
  if (s.interpolation == gltf_interpolation::step) return as_stored(k);
  const T td = s.input[k + 1] - s.input[k];
  const T u = (t - s.input[k]) / td;
  if (s.interpolation == gltf_interpolation::linear) return slerp(as_stored(k), as_stored(k + 1), u, arc::shortest);
  const quaternion<T> v = detail::gltf_hermite(s, k, u, td);
  // Tangents times a huge t_d overflow: the documented fallback is the LINEAR value.
  if (!is_finite(v)) return slerp(as_stored(k), as_stored(k + 1), u, arc::shortest);
  return normalized(v);
}

/// gltf_sample, checked: errc::invalid_argument for an empty sampler,
/// errc::non_finite for a NaN/infinite t or a CUBICSPLINE value that
/// overflows, errc::zero_norm when a CUBICSPLINE value comes out zero (the
/// exporter wrote v_k = −v_{k+1}).
/// @code
/// const float input[2] = {0, 1};
/// const float output[8] = {0, 0, 0, 1, 0, 0, 0.7071068f, 0.7071068f};
/// const gltf_rotation_sampler<float> s = try_make_gltf_rotation_sampler(input, 2, output, 8, gltf_interpolation::linear).value();
/// std::cout << degrees_from_radians(angle(try_gltf_sample(s, 0.5f).value())) << '\n';
/// // → 45
/// @endcode
template <class T> result<quaternion<T>> try_gltf_sample(const gltf_rotation_sampler<T>& s, T t) noexcept {
  if (s.count == 0 || s.input == nullptr || s.output == nullptr)
    return error{errc::invalid_argument, "gltf_sample: the sampler has no keyframes"};
  if (!std::isfinite(t)) return error{errc::non_finite, "gltf_sample: `t` is NaN or infinite"};
  if (s.interpolation == gltf_interpolation::cubic_spline && s.count > 1 && t > s.input[0] && t < s.input[s.count - 1]) {
    const std::size_t k = detail::keyframe_segment_search(s.input, s.count, t);
    const T td = s.input[k + 1] - s.input[k];
    const quaternion<T> v = detail::gltf_hermite(s, k, (t - s.input[k]) / td, td);
    if (t != s.input[k] && !is_finite(v))
      return error{errc::non_finite, "gltf_sample: the CUBICSPLINE value overflows here (tangents times the key interval)"};
    if (t != s.input[k] && !try_normalized(v))
      return error{errc::zero_norm, "gltf_sample: the CUBICSPLINE value is zero here (keys v_k = -v_k+1)"};
  }
  return gltf_sample(s, t);
}

}  // namespace quatkit
