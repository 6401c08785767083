// quatkit/look_rotation.hpp — the orientation that looks along a direction
// with a given "up" (a camera or an object facing a target).
#pragma once

#include <cmath>
#include <limits>

#include "algebra.hpp"
#include "from_two_vectors.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "vec3.hpp"

namespace quatkit {

/// Which local axis `look_rotation` points along `forward`.
enum class look_forward {
  negative_z,  ///< local −Z looks forward: OpenGL / glTF cameras, GLM `quatLookAtRH` (the default)
  positive_z,  ///< local +Z looks forward: GLM `quatLookAtLH`'s construction, Unity-style objects
};

namespace detail {
// The unit quaternion of the rotation matrix with orthonormal columns c0, c1,
// c2 (det +1), by Shepperd's method (J. Guidance Control 1(3):223, 1978):
// take the largest of 4w², 4x², 4y², 4z² from the trace and diagonal, the
// other three from off-diagonal sums/differences — no division by a small
// number.  Result has w ≥ 0 (canonical).
template <class T>
quaternion<T> look_rotation_from_columns(const vec3<T>& c0, const vec3<T>& c1, const vec3<T>& c2) noexcept {
  const T m00 = c0.x, m10 = c0.y, m20 = c0.z;
  const T m01 = c1.x, m11 = c1.y, m21 = c1.z;
  const T m02 = c2.x, m12 = c2.y, m22 = c2.z;
  const T tr = m00 + m11 + m22;
  quaternion<T> q;
  if (tr >= m00 && tr >= m11 && tr >= m22) {
    const T h = std::sqrt(T(1) + tr) / 2, k = T(1) / (4 * h);
    q = {h, (m21 - m12) * k, (m02 - m20) * k, (m10 - m01) * k};
  } else if (m00 >= m11 && m00 >= m22) {
    const T h = std::sqrt(T(1) + m00 - m11 - m22) / 2, k = T(1) / (4 * h);
    q = {(m21 - m12) * k, h, (m01 + m10) * k, (m02 + m20) * k};
  } else if (m11 >= m22) {
    const T h = std::sqrt(T(1) - m00 + m11 - m22) / 2, k = T(1) / (4 * h);
    q = {(m02 - m20) * k, (m01 + m10) * k, h, (m12 + m21) * k};
  } else {
    const T h = std::sqrt(T(1) - m00 - m11 + m22) / 2, k = T(1) / (4 * h);
    q = {(m10 - m01) * k, (m02 + m20) * k, (m12 + m21) * k, h};
  }
  return canonical(normalized(q));
}

// sin of the angle between unit forward and unit up below which they count
// as parallel: 16 ulp, the rounding noise of normalizing and crossing them.
template <class T> constexpr T look_parallel_tolerance() noexcept { return 16 * std::numeric_limits<T>::epsilon(); }
}  // namespace detail

/// The rotation q that takes local −Z to the direction of `forward` and local
/// +Y to the direction of the component of `up` orthogonal to `forward`
/// (right-handed, the OpenGL/glTF camera convention, as GLM's
/// `quatLookAtRH(forward, up)`); local +X then goes to forward × up,
/// normalized (the camera's right).  With `look_forward::positive_z`, local
/// +Z goes to forward instead, +Y still to up's orthogonal part, and +X to
/// up × forward (GLM's `quatLookAtLH` construction; still a proper rotation
/// in right-handed axes).  Any non-zero lengths; unit result with w ≥ 0.
/// Algorithm: orthonormal frame by cross products of the normalized inputs,
/// then Shepperd's matrix → quaternion.  Accuracy: a few ulp when up is well
/// away from forward; the frame is ill-conditioned as up approaches ±forward.
/// Precondition: forward ≠ 0, up not parallel to forward (sin∠ > 16 ulp) and
/// ≠ 0.  Fallbacks (finite input): forward = 0 gives the identity; a zero or
/// parallel `up` is replaced by the world basis axis least aligned with
/// forward (the e_k of the smallest |forward_k|, first of x, y, z on ties):
/// looking along ±Y, up becomes +X; along ±X, +Y; along ±Z, +X.
/// NaN/inf propagate as NaN (`try_look_rotation` reports them).
template <class T>
quaternion<T> look_rotation(const vec3<T>& forward, const vec3<T>& up,
                            look_forward convention = look_forward::negative_z) noexcept {
  const vec3<T> f = detail::two_vectors_unit(forward);
  if (f.x == 0 && f.y == 0 && f.z == 0) return quaternion<T>::identity();
  vec3<T> right = cross(f, detail::two_vectors_unit(up));  // ‖·‖ = sin∠(forward, up)
  if (!(norm(right) > detail::look_parallel_tolerance<T>()))  // also taken for NaN: it propagates through f
    right = cross(f, detail::two_vectors_perpendicular(f));   // the fallback up, already ⊥ f
  right = detail::two_vectors_unit(right);
  const vec3<T> up_ortho = cross(right, f);  // unit: right ⊥ f, both unit
  if (convention == look_forward::negative_z) return detail::look_rotation_from_columns(right, up_ortho, -f);
  return detail::look_rotation_from_columns(-right, up_ortho, f);
}

/// Checked `look_rotation`: errc::non_finite for NaN/inf, errc::zero_norm
/// for a zero `forward` or `up`, errc::parallel_vectors when `up` is parallel
/// to `forward` (sin of their angle ≤ 16 ulp).
template <class T>
result<quaternion<T>> try_look_rotation(const vec3<T>& forward, const vec3<T>& up,
                                        look_forward convention = look_forward::negative_z) noexcept {
  if (!is_finite(forward)) return error{errc::non_finite, "look_rotation: `forward` has a NaN or infinite component"};
  if (!is_finite(up)) return error{errc::non_finite, "look_rotation: `up` has a NaN or infinite component"};
  if (forward.x == 0 && forward.y == 0 && forward.z == 0)
    return error{errc::zero_norm, "look_rotation: `forward` is the zero vector"};
  if (up.x == 0 && up.y == 0 && up.z == 0) return error{errc::zero_norm, "look_rotation: `up` is the zero vector"};
  const vec3<T> right = cross(detail::two_vectors_unit(forward), detail::two_vectors_unit(up));
  if (!(norm(right) > detail::look_parallel_tolerance<T>()))
    return error{errc::parallel_vectors, "look_rotation: `up` is parallel to `forward`"};
  return look_rotation(forward, up, convention);
}

}  // namespace quatkit
