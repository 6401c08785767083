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

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

#define POSE(p) QUAT(p), VEC(p##t)

// ---- batches over the heap: one pose and N points, N poses and N points, N pairs ----
namespace {
qk::component_order rigid_order(int order) noexcept { return order == 1 ? qk::component_order::xyzw : qk::component_order::wxyz; }
}  // namespace

#define QUATKIT_RIGID_BATCH(T, suffix)                                                                                  \
  EMSCRIPTEN_KEEPALIVE void qk_transform_points_##suffix(POSE(p), const T* in, T* out_points, std::size_t n) {        \
    const qk::pose<T> pose{qk::quaternion<T>::from_wxyz(T(pw), T(px), T(py), T(pz)), {T(ptx), T(pty), T(ptz)}};      \
    qk::transform_points(pose, in, out_points, n);                                                                     \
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

