// Raw exports: rotating vectors (quatkit/rotate.hpp), axis–angle
// (axis_angle.hpp) and the rotation vector (rotation_vector.hpp).
#include <emscripten/emscripten.h>

#include <quatkit/axis_angle.hpp>
#include <quatkit/rotate.hpp>
#include <quatkit/rotation_vector.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

extern "C" {

/// A non-finite q gives a non-finite result (every component of q reaches it), which the status reports.
EMSCRIPTEN_KEEPALIVE int qk_rotate_sandwich(QUAT(q), VEC(v)) {
  return store_finite(qk::rotate_sandwich(Q_(q), V_(v)), "rotate_sandwich: the result overflows");
}
EMSCRIPTEN_KEEPALIVE int qk_rotate_inverse(QUAT(q), VEC(v)) {
  return store_finite(qk::rotate_inverse(Q_(q), V_(v)), "rotate_inverse: the result overflows");
}

/// out: axis x, y, z, angle.
EMSCRIPTEN_KEEPALIVE void qk_to_axis_angle(QUAT(q)) {
  const qk::axis_angle<double> aa = qk::to_axis_angle(Q_(q));
  store(aa.axis);
  store(aa.angle, 3);
}
EMSCRIPTEN_KEEPALIVE void qk_angle(QUAT(q)) { store(qk::angle(Q_(q))); }

EMSCRIPTEN_KEEPALIVE int qk_from_rotation_vector(VEC(r)) { return store_result(qk::try_from_rotation_vector(V_(r))); }
EMSCRIPTEN_KEEPALIVE int qk_to_rotation_vector(QUAT(q)) { return store_result(qk::try_to_rotation_vector(Q_(q))); }

}  // extern "C"
