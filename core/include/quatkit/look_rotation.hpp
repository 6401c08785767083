// quatkit/look_rotation.hpp — the orientation that looks along a direction
// with a given "up" (a camera or an object facing a target).
#pragma once

#include <limits>

#include "algebra.hpp"
#include "from_matrix.hpp"
#include "from_two_vectors.hpp"
#include "matrix.hpp"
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
/// then `from_mat3` of the matrix with that frame as columns (Shepperd's
/// "largest of four", from_matrix.hpp).  Accuracy: a few ulp when up is well
/// away from forward; the frame is ill-conditioned as up approaches ±forward.
/// Precondition: forward ≠ 0, up not parallel to forward (sin∠ > 16 ulp) and
/// ≠ 0.  Fallbacks (finite input): forward = 0 gives the identity; a zero or
/// parallel `up` is replaced by the world basis axis least aligned with
/// forward (the e_k of the smallest |forward_k|, first of x, y, z on ties):
/// looking along ±Y, up becomes +X; along ±X, +Y; along ±Z, +X.
/// NaN/inf propagate as NaN (`try_look_rotation` reports them).
/// @code
/// // a camera looking down +x with +y up: its local -z points along +x
/// const quatd q = look_rotation(vec3d{1, 0, 0}, vec3d{0, 1, 0});
/// const vec3d f = rotate(q, vec3d{0, 0, -1});
/// std::cout << f.x << ' ' << f.y << ' ' << f.z << '\n';
/// // → 1 0 -2.22045e-16
/// @endcode
template <class T>
quaternion<T> look_rotation(const vec3<T>& forward, const vec3<T>& up,
                            look_forward convention = look_forward::negative_z) noexcept {
  if (!is_finite(forward) || !is_finite(up)) {  // documented: NaN/inf propagate (the fallback would hide them)
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return quaternion<T>::from_wxyz(nan, nan, nan, nan);
  }
  const vec3<T> f = normalized(forward);
  if (f.x == 0 && f.y == 0 && f.z == 0) return quaternion<T>::identity();
  vec3<T> right = cross(f, normalized(up));  // ‖·‖ = sin∠(forward, up)
  if (!(norm(right) > detail::look_parallel_tolerance<T>()))  // also taken for NaN: it propagates through f
    right = cross(f, detail::two_vectors_perpendicular(f));   // the fallback up, already ⊥ f
  right = normalized(right);
  const vec3<T> up_ortho = cross(right, f);  // unit: right ⊥ f, both unit
  // The columns are the images of local +X, +Y, +Z; from_mat3 returns w ≥ 0.
  if (convention == look_forward::negative_z) return from_mat3(mat3<T>::from_columns(right, up_ortho, -f));
  return from_mat3(mat3<T>::from_columns(-right, up_ortho, f));
}

/// Checked `look_rotation`: errc::non_finite for NaN/inf, errc::zero_norm
/// for a zero `forward` or `up`, errc::parallel_vectors when `up` is parallel
/// to `forward` (sin of their angle ≤ 16 ulp), errc::invalid_argument for a
/// `convention` outside the enum (the unchecked form treats it as positive_z).
/// @code
/// std::cout << to_string(try_look_rotation(vec3d{0, 1, 0}, vec3d{0, 2, 0}).error().code) << '\n';
/// // → parallel_vectors
/// @endcode
template <class T>
result<quaternion<T>> try_look_rotation(const vec3<T>& forward, const vec3<T>& up,
                                        look_forward convention = look_forward::negative_z) noexcept {
  if (!is_finite(forward)) return error{errc::non_finite, "look_rotation: `forward` has a NaN or infinite component"};
  if (!is_finite(up)) return error{errc::non_finite, "look_rotation: `up` has a NaN or infinite component"};
  if (forward.x == 0 && forward.y == 0 && forward.z == 0)
    return error{errc::zero_norm, "look_rotation: `forward` is the zero vector"};
  if (up.x == 0 && up.y == 0 && up.z == 0) return error{errc::zero_norm, "look_rotation: `up` is the zero vector"};
  if (convention != look_forward::negative_z && convention != look_forward::positive_z)
    return error{errc::invalid_argument, "look_rotation: `convention` is not a look_forward value (negative_z, positive_z)"};
  const vec3<T> right = cross(normalized(forward), normalized(up));
  if (!(norm(right) > detail::look_parallel_tolerance<T>()))
    return error{errc::parallel_vectors, "look_rotation: `up` is parallel to `forward`"};
  return look_rotation(forward, up, convention);
}

}  // namespace quatkit
