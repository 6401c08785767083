// Raw exports: rigid motion (quatkit/pose.hpp, trs.hpp, dual_quaternion.hpp,
// screw.hpp, skinning.hpp, rigid_batch.hpp).  Same convention as the other
// sources (scratch.hpp): operands as doubles, results in `out`, status 0 or
// 1 + errc.  A pose crosses as 7 doubles (w, x, y, z, tx, ty, tz), a dual
// quaternion as 8 (real w, x, y, z, dual w, x, y, z), a 4×4 as 16
// column-major.  (The batch and skinning kernels are in rigid_kernels.cpp, the pose text
// exports in rigid_text.cpp.)
#include <emscripten/emscripten.h>

#include <cstddef>
#include <cstdint>

#include <quatkit/dual_quaternion.hpp>
#include <quatkit/from_matrix.hpp>
#include <quatkit/pose.hpp>
#include <quatkit/screw.hpp>
#include <quatkit/skinning.hpp>
#include <quatkit/trs.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

namespace {

using P = qk::posed;
using DQ = qk::dualquatd;

void put(const P& p) noexcept {
  store(p.rotation, 0);
  store(p.translation, 4);
}
void put(const DQ& d) noexcept {
  store(d.real, 0);
  store(d.dual, 4);
}
void put(const M4& m) noexcept { store(m); }
void put(const Q& q) noexcept { store(q); }
void put(const V& v) noexcept { store(v); }
void put(const qk::trs<double>& a) noexcept {
  store(a.translation, 0);
  store(a.rotation, 3);
  store(a.scale, 7);
}
void put(const qk::exp_coords<double>& xi) noexcept {
  for (int k = 0; k < 6; ++k) out[k] = xi[k];
}
void put(const qk::dual_number<double>& n) noexcept {
  out[0] = n.real;
  out[1] = n.dual;
}
void put(const qk::screw_motion<double>& s) noexcept {
  store(s.direction, 0);
  store(s.moment, 3);
  out[6] = s.angle;
  out[7] = s.displacement;
  out[8] = qk::pitch(s);  // +inf for a pure translation, by definition (the JS layer makes it null)
}

bool finite_all(int count) noexcept {
  for (int k = 0; k < count; ++k)
    if (!(out[k] - out[k] == 0)) return false;
  return true;
}

/// An unchecked core result: stored, or errc::non_finite when any of its
/// first `count` numbers overflowed.
template <class R> int put_finite(const R& r, int count, const char* overflow) noexcept {
  put(r);
  if (!finite_all(count)) return fail({qk::errc::non_finite, overflow, 0});
  return 0;
}
/// A checked core result: stored, or its error recorded; a value with a
/// non-finite number among its first `count` is reported as an overflow
/// (`overflow`), so no infinity reaches JavaScript as a result.
template <class R> int put_result(const qk::result<R>& r, int count, const char* overflow) noexcept {
  if (!r) return fail(r.error());
  put(*r);
  if (!finite_all(count)) return fail({qk::errc::non_finite, overflow, 0});
  return 0;
}

M4 mat4_of(const double* m) noexcept {
  M4 r;
  for (std::size_t i = 0; i < 16; ++i) r.m[i] = m[i];
  return r;
}

}  // namespace

#define POSE(p) QUAT(p), VEC(p##t)
#define P_(p) P{Q_(p), V_(p##t)}
#define DQUAT(p) QUAT(p##r), QUAT(p##d)
#define DQ_(p) DQ{Q_(p##r), Q_(p##d)}

extern "C" {

// ---- poses ----
EMSCRIPTEN_KEEPALIVE int qk_pose_compose(POSE(a), POSE(b)) { return put_finite(P_(a) * P_(b), 7, "compose_poses: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_pose_inverse(POSE(p)) { return put_finite(qk::inverse(P_(p)), 7, "invert_pose: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_pose_make(POSE(p)) { return put_result(qk::try_make_pose(Q_(p), V_(pt)), 7, "make_pose: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_pose_transform_point(POSE(p), VEC(v)) {
  return put_finite(qk::transform_point(P_(p), V_(v)), 3, "transform_point: the result overflows");
}
EMSCRIPTEN_KEEPALIVE int qk_pose_transform_direction(POSE(p), VEC(v)) {
  return put_finite(qk::transform_direction(P_(p), V_(v)), 3, "transform_direction: the result overflows");
}
EMSCRIPTEN_KEEPALIVE int qk_pose_approx_equal(POSE(a), POSE(b), double tol) { return qk::approx_equal(P_(a), P_(b), tol); }

// ---- 4×4 and TRS (the 16 entries staged in the heap by the JS layer) ----
EMSCRIPTEN_KEEPALIVE int qk_pose_to_mat4(POSE(p)) { return put_finite(qk::to_mat4(P_(p)), 16, "pose_to_mat4: the result overflows"); }
/// tol NaN: the core's default tolerance (√ε).
EMSCRIPTEN_KEEPALIVE int qk_pose_from_mat4(const double* m, double tol) {
  return put_result(tol == tol ? qk::try_pose_from_mat4(mat4_of(m), tol) : qk::try_pose_from_mat4(mat4_of(m)), 7, "pose_from_mat4: the result overflows");
}
EMSCRIPTEN_KEEPALIVE int qk_from_mat4_without_translation(const double* m, double tol) {
  return put_result(tol == tol ? qk::try_from_mat4_without_translation(mat4_of(m), tol) : qk::try_from_mat4_without_translation(mat4_of(m)), 4,
                    "from_mat4: the result overflows");
}
EMSCRIPTEN_KEEPALIVE int qk_trs_to_mat4(VEC(t), QUAT(q), VEC(s)) {
  return put_finite(qk::to_mat4(qk::trs<double>{V_(t), Q_(q), V_(s)}), 16, "compose_trs: the result overflows");
}
EMSCRIPTEN_KEEPALIVE int qk_trs_decompose(const double* m, double tol) {
  return put_result(tol == tol ? qk::try_decompose_trs(mat4_of(m), tol) : qk::try_decompose_trs(mat4_of(m)), 10, "decompose_trs: the result overflows");
}

// ---- dual quaternions ----
EMSCRIPTEN_KEEPALIVE int qk_dq_from_pose(POSE(p)) { return put_finite(qk::from_pose(P_(p)), 8, "dual_quat_from_pose: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_dq_to_pose(DQUAT(s)) {
  return put_result(qk::try_to_pose(DQ_(s)), 7, "dual_quat_to_pose: the result overflows");
}
EMSCRIPTEN_KEEPALIVE int qk_dq_multiply(DQUAT(a), DQUAT(b)) { return put_finite(DQ_(a) * DQ_(b), 8, "multiply_dual_quats: the result overflows"); }
/// which: 0 the quaternion conjugate, 1 the dual-number one, 2 both.
EMSCRIPTEN_KEEPALIVE int qk_dq_conjugate(DQUAT(s), int which) {
  const DQ d = DQ_(s);
  put(which == 0 ? qk::quaternion_conjugate(d) : which == 1 ? qk::dual_conjugate(d) : qk::combined_conjugate(d));
  return 0;
}
EMSCRIPTEN_KEEPALIVE int qk_dq_norm(DQUAT(s)) { return put_finite(qk::norm(DQ_(s)), 2, "dual_quat_norm: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_dq_normalize(DQUAT(s)) { return put_result(qk::try_normalized(DQ_(s)), 8, "normalize_dual_quat: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_dq_inverse(DQUAT(s)) { return put_result(qk::try_inverse(DQ_(s)), 8, "invert_dual_quat: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_dq_exp(DQUAT(s)) { return put_result(qk::try_exp(DQ_(s)), 8, "dual_quat_exp: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_dq_log(DQUAT(s)) { return put_result(qk::try_log(DQ_(s)), 8, "dual_quat_log: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_dq_pow(DQUAT(s), double t) { return put_result(qk::try_pow(DQ_(s), t), 8, "dual_quat_pow: the result overflows"); }
/// n dual quaternions (8 doubles each, real then dual, w x y z) and n weights in the heap.
EMSCRIPTEN_KEEPALIVE int qk_dq_blend(const double* dqs, const double* weights, std::size_t n) {
  return put_result(qk::try_blend_dual_quaternions(reinterpret_cast<const DQ*>(dqs), weights, n), 8, "blend_dual_quats: the result overflows");
}

// ---- screw motion ----
EMSCRIPTEN_KEEPALIVE int qk_sclerp(POSE(a), POSE(b), double t) { return put_result(qk::try_sclerp(P_(a), P_(b), t), 7, "sclerp: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_to_exp_coords(POSE(p)) {
  const qk::result<P> u = qk::try_make_pose(Q_(p), V_(pt));
  if (!u) return fail({u.error().code, u.error().code == qk::errc::zero_norm ? "to_exp_coords: the rotation of `p` is zero" : "to_exp_coords: `p` has a NaN or infinite component", 0});
  return put_finite(qk::to_exp_coords(*u), 6, "to_exp_coords: the result overflows");
}
EMSCRIPTEN_KEEPALIVE int qk_from_exp_coords(double rx, double ry, double rz, double vx, double vy, double vz) {
  return put_result(qk::try_from_exp_coords(qk::exp_coords<double>{rx, ry, rz, vx, vy, vz}), 7, "from_exp_coords: the result overflows");
}
EMSCRIPTEN_KEEPALIVE int qk_to_screw(POSE(p)) {
  const qk::result<P> u = qk::try_make_pose(Q_(p), V_(pt));
  if (!u) return fail({u.error().code, u.error().code == qk::errc::zero_norm ? "to_screw: the rotation of `p` is zero" : "to_screw: `p` has a NaN or infinite component", 0});
  return put_finite(qk::to_screw(*u), 8, "to_screw: the result overflows");
}
EMSCRIPTEN_KEEPALIVE int qk_from_screw(VEC(l), VEC(m), double angle, double displacement) {
  return put_result(qk::try_from_screw(qk::screw_motion<double>{V_(l), V_(m), angle, displacement}), 7, "from_screw: the result overflows");
}

}  // extern "C"
