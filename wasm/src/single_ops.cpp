// Single operations on double precision quaternions, over the scratch area.
// Each function reads its operands from `in`, calls the core, writes `out`.
// Thin by design: no math here, only loads, a core call and stores.
#include <emscripten/emscripten.h>

#include <quatkit/quatkit.hpp>

#include "scratch.hpp"

using namespace quatkit;
using namespace quatkit_wasm;

namespace {
using Q = quatd;
using V = vec3d;
Q load_q(int at) noexcept { return Q::from_wxyz(in[at], in[at + 1], in[at + 2], in[at + 3]); }
V load_v(int at) noexcept { return {in[at], in[at + 1], in[at + 2]}; }
void store(int at, const Q& q) noexcept {
  out[at] = q.w;
  out[at + 1] = q.x;
  out[at + 2] = q.y;
  out[at + 3] = q.z;
}
void store(int at, const V& v) noexcept {
  out[at] = v.x;
  out[at + 1] = v.y;
  out[at + 2] = v.z;
}
void store(int at, const mat3d& m) noexcept {
  for (int i = 0; i < 9; ++i) out[at + i] = m.m[static_cast<std::size_t>(i)];
}
mat3d load_m3(int at) noexcept {
  mat3d m;
  for (int i = 0; i < 9; ++i) m.m[static_cast<std::size_t>(i)] = in[at + i];
  return m;
}
template <class R> int store_result(const result<R>& r) noexcept {
  if (!r) return fail(r.error());
  store(0, *r);
  return 0;
}
}  // namespace

extern "C" {

EMSCRIPTEN_KEEPALIVE double* qk_scratch() { return scratch; }
EMSCRIPTEN_KEEPALIVE const char* qk_error_message() { return last_error_message; }

// ---- algebra (sheet §3–4) ----
EMSCRIPTEN_KEEPALIVE void qk_multiply() { store(0, load_q(0) * load_q(4)); }
EMSCRIPTEN_KEEPALIVE void qk_add() { store(0, load_q(0) + load_q(4)); }
EMSCRIPTEN_KEEPALIVE void qk_subtract() { store(0, load_q(0) - load_q(4)); }
EMSCRIPTEN_KEEPALIVE void qk_scale() { store(0, in[4] * load_q(0)); }
EMSCRIPTEN_KEEPALIVE double qk_dot() { return dot(load_q(0), load_q(4)); }
EMSCRIPTEN_KEEPALIVE double qk_norm() { return norm(load_q(0)); }
EMSCRIPTEN_KEEPALIVE double qk_squared_norm() { return squared_norm(load_q(0)); }
EMSCRIPTEN_KEEPALIVE void qk_conjugate() { store(0, conjugate(load_q(0))); }
EMSCRIPTEN_KEEPALIVE void qk_normalize() { store(0, normalized(load_q(0))); }
EMSCRIPTEN_KEEPALIVE int qk_try_normalize() { return store_result(try_normalized(load_q(0))); }
EMSCRIPTEN_KEEPALIVE int qk_try_inverse() { return store_result(try_inverse(load_q(0))); }
EMSCRIPTEN_KEEPALIVE int qk_is_unit() { return is_unit(load_q(0), in[4]); }
EMSCRIPTEN_KEEPALIVE int qk_approx_equal() { return approx_equal(load_q(0), load_q(4), in[8]); }
EMSCRIPTEN_KEEPALIVE int qk_same_rotation() { return same_rotation(load_q(0), load_q(4), in[8]); }
EMSCRIPTEN_KEEPALIVE void qk_canonical() { store(0, canonical(load_q(0))); }

// ---- rotation of vectors (sheet §5) ----
EMSCRIPTEN_KEEPALIVE void qk_rotate() { store(0, rotate(load_q(0), load_v(4))); }
EMSCRIPTEN_KEEPALIVE void qk_rotate_sandwich() { store(0, rotate_sandwich(load_q(0), load_v(4))); }
EMSCRIPTEN_KEEPALIVE void qk_rotate_inverse() { store(0, rotate_inverse(load_q(0), load_v(4))); }

// ---- axis–angle ----
EMSCRIPTEN_KEEPALIVE int qk_try_from_axis_angle() { return store_result(try_from_axis_angle(load_v(0), in[3])); }
EMSCRIPTEN_KEEPALIVE void qk_to_axis_angle() {
  const axis_angle<double> aa = to_axis_angle(load_q(0));
  store(0, aa.axis);
  out[3] = aa.angle;
}
EMSCRIPTEN_KEEPALIVE double qk_angle() { return angle(load_q(0)); }

// ---- matrices (sheet §6 and note 8) ----
EMSCRIPTEN_KEEPALIVE void qk_to_mat3() { store(0, to_mat3(load_q(0))); }
EMSCRIPTEN_KEEPALIVE void qk_to_mat3_normalized() { store(0, to_mat3_normalized(load_q(0))); }
EMSCRIPTEN_KEEPALIVE void qk_to_mat4() {
  const mat4d m = to_mat4(load_q(0), load_v(4));
  for (int i = 0; i < 16; ++i) out[i] = m.m[static_cast<std::size_t>(i)];
}
EMSCRIPTEN_KEEPALIVE int qk_try_from_mat3() { return store_result(try_from_mat3(load_m3(0), in[9])); }
EMSCRIPTEN_KEEPALIVE int qk_try_from_mat3_orthogonalized() { return store_result(try_from_mat3_orthogonalized(load_m3(0))); }
EMSCRIPTEN_KEEPALIVE double qk_orthogonality_error() { return orthogonality_error(load_m3(0)); }
EMSCRIPTEN_KEEPALIVE double qk_determinant() { return determinant(load_m3(0)); }

// ---- interpolation (sheet §7, done right) ----
EMSCRIPTEN_KEEPALIVE void qk_slerp() { store(0, slerp(load_q(0), load_q(4), in[8], static_cast<arc>(static_cast<int>(in[9])))); }
EMSCRIPTEN_KEEPALIVE void qk_nlerp() { store(0, nlerp(load_q(0), load_q(4), in[8], static_cast<arc>(static_cast<int>(in[9])))); }

}  // extern "C"
