// Raw exports: the rigid-motion kernels over heap arrays (quatkit/rigid_batch.hpp,
// skinning.hpp), f32 and f64.  Joint indices arrive as u16: wasm/js/rigid.js
// copies glTF's JOINTS_0 into the heap anyway, and widens an unsigned-byte one
// on the way (the core's u8 kernels are the same code; instantiating them here
// too cost 9 KB of .wasm).  A hot source (-O3, wasm/CMakeLists.txt); the single
// rigid operations are in rigid.cpp, built for size.  Poses arrive as 7
// scalars [q in `order` (0 wxyz, 1 xyzw), tx, ty, tz]; a status is 0 or 1 + errc.
#include <emscripten/emscripten.h>

#include <cstddef>
#include <cstdint>

#include <quatkit/dual_quaternion.hpp>
#include <quatkit/rigid_batch.hpp>
#include <quatkit/skinning.hpp>

#ifdef __wasm_simd128__
#include <wasm_simd128.h>
#endif

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

#define POSE(p) QUAT(p), VEC(p##t)

// ---- batches over the heap: one pose and N points, N poses and N points, N pairs ----
namespace {
qk::component_order rigid_order(int order) noexcept { return order == 1 ? qk::component_order::xyzw : qk::component_order::wxyz; }

/// qk::transform_points (rigid_batch.hpp), the kernel the wasm export runs.
/// In the simd build, for float, one f32x4 per point holds its three results
/// (for double, one f64x2 holds x and y):
/// the matrix's columns times splats of x, y and z, plus t — the core loop's
/// multiplies and adds, in its order and without fusing, so the results are
/// the core's bit for bit (tests/wasm/rigid.test.js).  Clang's auto-vectorizer
/// did not gain on the interleaved x y z layout (bench/notes.md); this is
/// 11 instructions per point for the scalar loop's 24.  Point i is read before
/// it is written and no store touches another point, so in place is allowed.
template <class T> void transform_points_kernel(const qk::pose<T>& pose, const T* in, T* out, std::size_t n) noexcept {
#ifdef __wasm_simd128__
  if constexpr (sizeof(T) == 4) {
    const qk::mat3<T> r = qk::to_mat3(pose.rotation);
    const v128_t c0 = wasm_f32x4_make(r.m[0], r.m[1], r.m[2], 0), c1 = wasm_f32x4_make(r.m[3], r.m[4], r.m[5], 0);
    const v128_t c2 = wasm_f32x4_make(r.m[6], r.m[7], r.m[8], 0);
    const v128_t t = wasm_f32x4_make(pose.translation.x, pose.translation.y, pose.translation.z, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const T* p = in + 3 * i;
      const v128_t x = wasm_v128_load32_splat(p), y = wasm_v128_load32_splat(p + 1), z = wasm_v128_load32_splat(p + 2);
      const v128_t v = wasm_f32x4_add(wasm_f32x4_add(wasm_f32x4_add(wasm_f32x4_mul(c0, x), wasm_f32x4_mul(c1, y)), wasm_f32x4_mul(c2, z)), t);
      wasm_v128_store64_lane(out + 3 * i, v, 0);
      wasm_v128_store32_lane(out + 3 * i + 2, v, 2);
    }
    return;
  } else {  // double: x and y of the result in one f64x2, z as in the core loop
    const qk::mat3<T> r = qk::to_mat3(pose.rotation);
    const v128_t c0 = wasm_f64x2_make(r.m[0], r.m[1]), c1 = wasm_f64x2_make(r.m[3], r.m[4]), c2 = wasm_f64x2_make(r.m[6], r.m[7]);
    const v128_t t = wasm_f64x2_make(pose.translation.x, pose.translation.y);
    const T m2 = r.m[2], m5 = r.m[5], m8 = r.m[8], tz = pose.translation.z;
    for (std::size_t i = 0; i < n; ++i) {
      // Loaded by the splat intrinsics, the scalars taken from their lanes: with
      // plain loads, Emscripten 3.1.6's clang folded them into splat loads placed
      // after the store of z, which read back the result when in place.
      const T* p = in + 3 * i;
      const v128_t xs = wasm_v128_load64_splat(p), ys = wasm_v128_load64_splat(p + 1), zs = wasm_v128_load64_splat(p + 2);
      const T x = wasm_f64x2_extract_lane(xs, 0), y = wasm_f64x2_extract_lane(ys, 0), z = wasm_f64x2_extract_lane(zs, 0);
      const v128_t v = wasm_f64x2_add(wasm_f64x2_add(wasm_f64x2_add(wasm_f64x2_mul(c0, xs), wasm_f64x2_mul(c1, ys)), wasm_f64x2_mul(c2, zs)), t);
      const T rz = m2 * x + m5 * y + m8 * z + tz;
      wasm_v128_store(out + 3 * i, v);
      out[3 * i + 2] = rz;
    }
    return;
  }
#endif
  qk::transform_points(pose, in, out, n);
}
}  // namespace

#define QUATKIT_RIGID_BATCH(T, suffix)                                                                                  \
  EMSCRIPTEN_KEEPALIVE void qk_transform_points_##suffix(POSE(p), const T* in, T* out_points, std::size_t n) {        \
    const qk::pose<T> pose{qk::quaternion<T>::from_wxyz(T(pw), T(px), T(py), T(pz)), {T(ptx), T(pty), T(ptz)}};      \
    transform_points_kernel(pose, in, out_points, n);                                                                  \
  }                                                                                                                    \
  EMSCRIPTEN_KEEPALIVE void qk_transform_points_each_##suffix(const T* poses, const T* in, T* out_points, std::size_t n, \
                                                              int order) {                                             \
    qk::transform_points_each(poses, rigid_order(order), in, out_points, n);                                           \
  }                                                                                                                    \
  EMSCRIPTEN_KEEPALIVE void qk_compose_pose_pairs_##suffix(const T* a, const T* b, T* out_poses, std::size_t n, int order) { \
    qk::compose_pairs(a, b, out_poses, n, rigid_order(order));                                                         \
  }

// Skinning: bones arrive as poses (7 scalars each in `order`) and are made
// dual quaternions in `scratch` (8 per bone); LBS takes 4×4 bone matrices.
#define QUATKIT_SKINNING(T, suffix, J, jname)                                                                          \
  EMSCRIPTEN_KEEPALIVE int qk_skin_dq_##suffix##_##jname(const T* positions, const J* joints, const T* weights,      \
                                                          std::size_t n, const T* poses, std::size_t n_bones, int order, \
                                                          T* scratch, T* out_points) {                                  \
    auto* bones = reinterpret_cast<qk::dual_quaternion<T>*>(scratch);                                                  \
    for (std::size_t b = 0; b < n_bones; ++b) {                                                                        \
      const T* p = poses + 7 * b;                                                                                      \
      const qk::quaternion<T> q = order == 1 ? qk::quaternion<T>::from_xyzw(p[0], p[1], p[2], p[3])                   \
                                             : qk::quaternion<T>::from_wxyz(p[0], p[1], p[2], p[3]);                  \
      bones[b] = qk::from_pose(qk::pose<T>{q, {p[4], p[5], p[6]}});                                                    \
    }                                                                                                                  \
    const qk::result<std::size_t> r = qk::try_skin_dual_quaternion(positions, joints, weights, n, bones, n_bones, out_points); \
    return r ? 0 : fail(r.error());                                                                                    \
  }                                                                                                                    \
  EMSCRIPTEN_KEEPALIVE int qk_skin_linear_##suffix##_##jname(const T* positions, const J* joints, const T* weights,  \
                                                              std::size_t n, const T* matrices, std::size_t n_bones,  \
                                                              T* out_points) {                                          \
    const qk::result<std::size_t> r = qk::try_skin_linear(positions, joints, weights, n,                               \
                                                          reinterpret_cast<const qk::mat4<T>*>(matrices), n_bones, out_points); \
    return r ? 0 : fail(r.error());                                                                                    \
  }

extern "C" {
QUATKIT_RIGID_BATCH(float, f32)
QUATKIT_RIGID_BATCH(double, f64)
QUATKIT_SKINNING(float, f32, std::uint16_t, u16)
QUATKIT_SKINNING(double, f64, std::uint16_t, u16)
}

