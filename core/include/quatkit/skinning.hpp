// quatkit/skinning.hpp — blending rigid motions and skinning vertices with
// them: dual-quaternion linear blending (DLB; Kavan, Collins, Žára and
// O'Sullivan, "Skinning with dual quaternions", I3D 2007) and, beside it for
// comparison, linear blend skinning (LBS: the weighted sum of the bone
// matrices, which collapses a twisted or bent joint — the "candy wrapper").
//
// Sign alignment.  σ and −σ are the same motion but blend differently, so
// each influence is first put in the same hemisphere as a pivot: σᵢ is used
// as −σᵢ when dot(rᵢ, r_pivot) < 0.  The pivot is the first influence (of
// the list, or of each vertex), or one given explicitly.  Weights need not
// sum to 1: DLB normalizes the blend, LBS divides by the sum of weights
// (equal to glTF's and three.js's plain weighted sum when the weights sum to
// 1, as glTF requires of WEIGHTS_0).
//
// Vertex layout (glTF's): positions (x, y, z), 3n scalars; JOINTS_0 four
// joint indices per vertex (unsigned 8-, 16- or 32-bit: the index type is
// a template parameter), 4n; WEIGHTS_0 four weights per vertex, 4n.
// Bones: unit dual quaternions (dual_quaternion.hpp; from_pose of each
// joint's skinning pose, i.e. jointWorld · inverseBind) for DLB, column-major
// 4×4 matrices (three.js's `boneMatrices`) for LBS.  A weight of exactly 0
// skips its joint (its index is not used: it need not be a valid bone).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "algebra.hpp"
#include "dual_quaternion.hpp"
#include "matrix.hpp"
#include "result.hpp"
#include "vec3.hpp"

namespace quatkit {

/// Σ wᵢ σᵢ with each σᵢ sign-aligned to `pivot`, normalized (both
/// constraints): Kavan et al.'s DLB of n unit dual quaternions.  When every
/// σᵢ is the same motion (up to sign), the result is that motion.
/// Precondition: the aligned sum has a non-zero real part (fails only for
/// weights summing to zero, or to nearly zero with negative weights).
/// Fallback: the identity (`normalized`'s).  n = 0 gives the identity.
/// @code
/// // halfway between no motion and a translation by (2, 0, 0)
/// const dualquatd bones[2] = {dualquatd::identity(), from_pose(posed::from_translation(vec3d{2, 0, 0}))};
/// const double weights[2] = {0.5, 0.5};
/// std::cout << format(to_pose(blend_dual_quaternions(bones, weights, 2))) << '\n';
/// // → {q: [1, (0, 0, 0)], t: (1, 0, 0)}
/// @endcode
template <class T>
dual_quaternion<T> blend_dual_quaternions(const dual_quaternion<T>* influences, const T* weights, std::size_t n,
                                          const quaternion<T>& pivot) noexcept {
  dual_quaternion<T> sum{quaternion<T>::zero(), quaternion<T>::zero()};
  for (std::size_t i = 0; i < n; ++i) {
    const T w = dot(influences[i].real, pivot) < 0 ? -weights[i] : weights[i];
    sum = sum + w * influences[i];
  }
  return normalized(sum);
}
/// DLB aligned to the first influence (see above).
template <class T>
dual_quaternion<T> blend_dual_quaternions(const dual_quaternion<T>* influences, const T* weights, std::size_t n) noexcept {
  return n == 0 ? dual_quaternion<T>::identity() : blend_dual_quaternions(influences, weights, n, influences[0].real);
}

/// Checked DLB aligned to the first influence: errc::empty_input for n = 0,
/// errc::non_finite for a NaN/inf weight or component (position: its
/// index), errc::zero_norm when the weights sum to zero (or the aligned blend
/// has a zero real part).
/// @code
/// const dualquatd bones[2] = {dualquatd::identity(), dualquatd::identity()};
/// const double weights[2] = {0.5, -0.5};
/// std::cout << to_string(try_blend_dual_quaternions(bones, weights, 2).error().code) << '\n';
/// // → zero_norm
/// @endcode
template <class T>
result<dual_quaternion<T>> try_blend_dual_quaternions(const dual_quaternion<T>* influences, const T* weights, std::size_t n) noexcept {
  if (n == 0) return error{errc::empty_input, "blend_dual_quaternions: no influences"};
  T total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(weights[i]) || !is_finite(influences[i]))
      return error{errc::non_finite, "blend_dual_quaternions: an influence or weight is NaN or infinite", i};
    total += weights[i];
  }
  if (total == 0) return error{errc::zero_norm, "blend_dual_quaternions: the weights sum to zero"};
  dual_quaternion<T> sum{quaternion<T>::zero(), quaternion<T>::zero()};
  for (std::size_t i = 0; i < n; ++i) {
    const T w = dot(influences[i].real, influences[0].real) < 0 ? -weights[i] : weights[i];
    sum = sum + w * influences[i];
  }
  const result<dual_quaternion<T>> u = try_normalized(sum);
  if (!u) return error{errc::zero_norm, "blend_dual_quaternions: the blend has a zero real part"};
  return *u;
}

namespace detail {
/// The sum Σ sₖ σₖ of one vertex's four influences, each sign-aligned to its
/// first non-zero-weight influence (r its real part, d its dual part); zero
/// when every weight is 0.
template <class T, class J>
void blend_one_dq(const J* joints, const T* weights, const dual_quaternion<T>* bones, quaternion<T>& r, quaternion<T>& d) noexcept {
  int first = 0;
  while (first < 4 && weights[first] == 0) ++first;
  r = quaternion<T>::zero();
  d = quaternion<T>::zero();
  if (first < 4) {
    // Branch-free: a zero-weight slot reads the pivot's bone instead of its
    // own (whose index need not be valid) and adds it with weight 0; the
    // pivot's own dot is ‖r‖² ≥ 0, so its weight keeps its sign.
    const J pivot_joint = joints[first];
    const quaternion<T> pivot = bones[pivot_joint].real;
    for (int k = 0; k < 4; ++k) {
      const T w = weights[k];
      const dual_quaternion<T>& b = bones[w == 0 ? pivot_joint : joints[k]];
      const T s = dot(b.real, pivot) < 0 ? -w : w;
      r += s * b.real;
      d += s * b.dual;
    }
  }
}

// With r̂ = r/‖r‖ and d̂ = d/‖r‖ every term of the formula is a product of
// two of them: scale once by 1/‖r‖² instead of normalizing (no square
// root; as fast as the Eigen loop of bench/native/rigid_bench.cpp).  Blends
// of unit bones with weights up to 2³² in sum take that path; tiny or huge
// ones (and NaN) are normalized first, so no product under- or overflows.
template <class T> constexpr bool blend_norm_in_range(T n2) noexcept {
  return n2 >= std::numeric_limits<T>::min() && n2 <= T(4294967296.0);
}

/// Kavan's formula on the unnormalized blend (r, d), n2 = ‖r‖² (see skin_one_dq).
template <class T>
constexpr vec3<T> move_by_blend(const vec3<T>& p, const quaternion<T>& r, const quaternion<T>& d, T n2) noexcept {
  const T inv2 = T(1) / n2;
  const vec3<T> rv{r.x, r.y, r.z}, dv{d.x, d.y, d.z};
  const T rw = r.w, dw = d.w;
  return p + (T(2) * inv2) * (cross(rv, cross(rv, p) + rw * p) + (rw * dv - dw * rv + cross(rv, dv)));
}

/// DLB of one vertex's four influences, aligned to its first non-zero-weight
/// influence, applied to x with Kavan's formula on the unnormalized blend
/// (r, d): x' = x + 2 r̂ᵥ × (r̂ᵥ × x + r̂_w x) + 2 (r̂_w d̂ᵥ − d̂_w r̂ᵥ + r̂ᵥ × d̂ᵥ),
/// r̂ = r/‖r‖, d̂ = d/‖r‖ (d's part along r does not move the point, so the
/// second constraint need not be enforced).  False when the blend's real
/// part is zero (x is then left as it is).
template <class T, class J>
bool skin_one_dq(const T* x, const J* joints, const T* weights, const dual_quaternion<T>* bones, T* out) noexcept {
  const vec3<T> p{x[0], x[1], x[2]};
  quaternion<T> r, d;
  blend_one_dq(joints, weights, bones, r, d);
  T n2 = squared_norm(r);
  if (!blend_norm_in_range(n2)) {
    const T n = norm(r);
    if (!(n > 0)) {
      out[0] = p.x;
      out[1] = p.y;
      out[2] = p.z;
      return false;
    }
    r = r / n;
    d = d / n;
    n2 = 1;
  }
  const vec3<T> moved = move_by_blend(p, r, d, n2);
  out[0] = moved.x;
  out[1] = moved.y;
  out[2] = moved.z;
  return true;
}

/// skin_one_dq for `block` vertices at once, bit for bit: the blends one by
/// one, then Kavan's formula (a division and ~40 operations) over
/// structure-of-arrays locals, a loop the compiler vectorizes.  A block with
/// a blend off the fast path takes skin_one_dq vertex by vertex.
template <class T, class J>
void skin_block_dq(const T* x, const J* joints, const T* weights, const dual_quaternion<T>* bones, T* out) noexcept {
  constexpr std::size_t block = 8;
  T rw[block], rx[block], ry[block], rz[block], dw[block], dx[block], dy[block], dz[block], n2[block];
  T px[block], py[block], pz[block];
  bool fast = true;
  for (std::size_t j = 0; j < block; ++j) {
    quaternion<T> r, d;
    blend_one_dq(joints + 4 * j, weights + 4 * j, bones, r, d);
    rw[j] = r.w, rx[j] = r.x, ry[j] = r.y, rz[j] = r.z;
    dw[j] = d.w, dx[j] = d.x, dy[j] = d.y, dz[j] = d.z;
    n2[j] = squared_norm(r);
    fast &= blend_norm_in_range(n2[j]);
    px[j] = x[3 * j], py[j] = x[3 * j + 1], pz[j] = x[3 * j + 2];
  }
  if (!fast) {
    for (std::size_t j = 0; j < block; ++j) skin_one_dq(x + 3 * j, joints + 4 * j, weights + 4 * j, bones, out + 3 * j);
    return;
  }
  for (std::size_t j = 0; j < block; ++j) {
    const vec3<T> m = move_by_blend(vec3<T>{px[j], py[j], pz[j]}, quaternion<T>::from_wxyz(rw[j], rx[j], ry[j], rz[j]),
                                    quaternion<T>::from_wxyz(dw[j], dx[j], dy[j], dz[j]), n2[j]);
    px[j] = m.x, py[j] = m.y, pz[j] = m.z;
  }
  for (std::size_t j = 0; j < block; ++j) out[3 * j] = px[j], out[3 * j + 1] = py[j], out[3 * j + 2] = pz[j];
}

template <class T, class J>
bool skin_one_linear(const T* x, const J* joints, const T* weights, const mat4<T>* bones, T* out) noexcept {
  T sx = 0, sy = 0, sz = 0, total = 0;
  const T px = x[0], py = x[1], pz = x[2];
  for (int k = 0; k < 4; ++k) {
    const T w = weights[k];
    if (w == 0) continue;
    const std::array<T, 16>& m = bones[joints[k]].m;
    sx += w * (m[0] * px + m[4] * py + m[8] * pz + m[12]);
    sy += w * (m[1] * px + m[5] * py + m[9] * pz + m[13]);
    sz += w * (m[2] * px + m[6] * py + m[10] * pz + m[14]);
    total += w;
  }
  if (total == 0) {
    out[0] = px;
    out[1] = py;
    out[2] = pz;
    return false;
  }
  const T inv = T(1) / total;
  out[0] = sx * inv;
  out[1] = sy * inv;
  out[2] = sz * inv;
  return true;
}

/// The checks shared by the two checked kernels, before anything is written.
template <class T, class J>
result<std::size_t> check_skinning_input(const T* positions, const J* joints, const T* weights, std::size_t n_vertices,
                                         std::size_t n_bones, const char* const messages[5]) noexcept {
  for (std::size_t v = 0; v < n_vertices; ++v) {
    T total = 0;
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(positions[3 * v + k])) return error{errc::non_finite, messages[0], v};
    for (int k = 0; k < 4; ++k) {
      const T w = weights[4 * v + k];
      if (!std::isfinite(w)) return error{errc::non_finite, messages[1], v};
      if (w < 0) return error{errc::invalid_argument, messages[4], v};
      if (w != 0 && static_cast<std::size_t>(joints[4 * v + k]) >= n_bones) return error{errc::invalid_argument, messages[2], v};
      total += w;
    }
    if (total == 0) return error{errc::zero_norm, messages[3], v};
  }
  return n_vertices;
}
}  // namespace detail

/// Dual-quaternion skinning of n vertices (DLB per vertex, aligned to the
/// vertex's first non-zero-weight influence): out[v] = the blend of
/// bones[joints[4v + k]] with weights[4v + k], k < 4, applied to
/// positions[v].  Unchecked: joint indices must be < the number of bones.
/// Fallback: a vertex whose weights are all zero is copied unchanged.
/// out == positions is allowed.
/// @code
/// // one vertex, bound half to a bone that stays and half to one that turns 90° about z
/// const dualquatd bones[2] = {dualquatd::identity(), from_pose(posed::from_rotation(from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0))))};
/// const double position[3] = {1, 0, 0};
/// const int joints[4] = {0, 1, 0, 0};
/// const double weights[4] = {0.5, 0.5, 0, 0};
/// double out[3];
/// skin_dual_quaternion(position, joints, weights, 1, bones, out);
/// // turned 45°, at distance 1 from the axis: no candy-wrapper collapse
/// std::cout << out[0] << ' ' << out[1] << ' ' << std::hypot(out[0], out[1]) << '\n';
/// // → 0.707107 0.707107 1
/// @endcode
template <class T, class J>
void skin_dual_quaternion(const T* positions, const J* joints, const T* weights, std::size_t n_vertices,
                          const dual_quaternion<T>* bones, T* out) noexcept {
  std::size_t v = 0;
#if !defined(__wasm__)  // (the wasm build of the rigid kernels is not vectorized: there the blocks measured 5 % slower)
  for (const std::size_t blocks_end = n_vertices - n_vertices % 8; v < blocks_end; v += 8)
    detail::skin_block_dq(positions + 3 * v, joints + 4 * v, weights + 4 * v, bones, out + 3 * v);
#endif
  for (; v < n_vertices; ++v) detail::skin_one_dq(positions + 3 * v, joints + 4 * v, weights + 4 * v, bones, out + 3 * v);
}

/// Linear blend skinning of n vertices: out[v] = Σ wₖ Mₖ positions[v] / Σ wₖ
/// over the vertex's four (joint, weight) pairs, Mₖ column-major 4×4 bone
/// matrices.  Same layout, preconditions and fallback as `skin_dual_quaternion`.
/// @code
/// // the same vertex with linear blending: the matrices' average pulls it inwards
/// const mat4d bones[2] = {mat4d::identity(), to_mat4(from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0)))};
/// const double position[3] = {1, 0, 0};
/// const int joints[4] = {0, 1, 0, 0};
/// const double weights[4] = {0.5, 0.5, 0, 0};
/// double out[3];
/// skin_linear(position, joints, weights, 1, bones, out);
/// std::cout << out[0] << ' ' << out[1] << ' ' << std::hypot(out[0], out[1]) << '\n';
/// // → 0.5 0.5 0.707107
/// @endcode
template <class T, class J>
void skin_linear(const T* positions, const J* joints, const T* weights, std::size_t n_vertices, const mat4<T>* bones, T* out) noexcept {
  for (std::size_t v = 0; v < n_vertices; ++v) detail::skin_one_linear(positions + 3 * v, joints + 4 * v, weights + 4 * v, bones, out + 3 * v);
}

/// Checked `skin_dual_quaternion`: all input is checked before anything is
/// written, and on error nothing is.  Per vertex (error.position: the
/// vertex): errc::non_finite for a NaN/inf position or weight,
/// errc::invalid_argument for a negative weight or a joint index ≥ n_bones
/// with a non-zero weight, errc::zero_norm for weights summing to zero.  Per
/// bone (position: the bone): errc::non_finite for a NaN/inf component,
/// errc::zero_norm for a zero real part.  Returns n_vertices.
/// @code
/// const dualquatd bones[1] = {dualquatd::identity()};
/// const double position[3] = {1, 0, 0};
/// const int joints[4] = {3, 0, 0, 0};  // no bone 3
/// const double weights[4] = {1, 0, 0, 0};
/// double out[3];
/// const auto r = try_skin_dual_quaternion(position, joints, weights, 1, bones, 1, out);
/// std::cout << to_string(r.error().code) << ": " << r.error().message << '\n';
/// // → invalid_argument: skin_dual_quaternion: a joint index is out of range of the bones
/// @endcode
template <class T, class J>
result<std::size_t> try_skin_dual_quaternion(const T* positions, const J* joints, const T* weights, std::size_t n_vertices,
                                             const dual_quaternion<T>* bones, std::size_t n_bones, T* out) noexcept {
  static const char* const messages[5] = {"skin_dual_quaternion: a position is NaN or infinite",
                                          "skin_dual_quaternion: a weight is NaN or infinite",
                                          "skin_dual_quaternion: a joint index is out of range of the bones",
                                          "skin_dual_quaternion: the weights of a vertex sum to zero",
                                          "skin_dual_quaternion: a weight is negative (glTF weights are >= 0)"};
  for (std::size_t b = 0; b < n_bones; ++b) {
    if (!is_finite(bones[b])) return error{errc::non_finite, "skin_dual_quaternion: a bone has a NaN or infinite component", b};
    if (!(norm(bones[b].real) > 0)) return error{errc::zero_norm, "skin_dual_quaternion: a bone has a zero real part", b};
  }
  const result<std::size_t> ok = detail::check_skinning_input(positions, joints, weights, n_vertices, n_bones, messages);
  if (!ok) return ok;
  // Non-negative weights with a non-zero sum, and bones with non-zero real
  // parts: each aligned blend has r·pivot ≥ w₀‖pivot‖² > 0, so no vertex
  // takes the fallback.
  skin_dual_quaternion(positions, joints, weights, n_vertices, bones, out);
  return n_vertices;
}

/// Checked `skin_linear`: the checks of `try_skin_dual_quaternion` (bones:
/// NaN/inf entries), nothing written on error.
/// @code
/// const mat4d bones[1] = {mat4d::identity()};
/// const double position[3] = {1, 2, 3};
/// const int joints[4] = {0, 0, 0, 0};
/// const double weights[4] = {1, 0, 0, 0};
/// double out[3];
/// std::cout << try_skin_linear(position, joints, weights, 1, bones, 1, out).value() << ' ' << out[2] << '\n';
/// // → 1 3
/// @endcode
template <class T, class J>
result<std::size_t> try_skin_linear(const T* positions, const J* joints, const T* weights, std::size_t n_vertices,
                                    const mat4<T>* bones, std::size_t n_bones, T* out) noexcept {
  static const char* const messages[5] = {"skin_linear: a position is NaN or infinite", "skin_linear: a weight is NaN or infinite",
                                          "skin_linear: a joint index is out of range of the bones",
                                          "skin_linear: the weights of a vertex sum to zero",
                                          "skin_linear: a weight is negative (glTF weights are >= 0)"};
  for (std::size_t b = 0; b < n_bones; ++b)
    for (T c : bones[b].m)
      if (!std::isfinite(c)) return error{errc::non_finite, "skin_linear: a bone matrix has a NaN or infinite entry", b};
  const result<std::size_t> ok = detail::check_skinning_input(positions, joints, weights, n_vertices, n_bones, messages);
  if (!ok) return ok;
  skin_linear(positions, joints, weights, n_vertices, bones, out);
  return n_vertices;
}

}  // namespace quatkit
