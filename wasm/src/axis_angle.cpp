// Raw exports: axis–angle (quatkit/axis_angle.hpp) and the rotation vector
// (rotation_vector.hpp), built at -O3 (at -Oz or -Os toAxisAngle took 69 ns
// instead of 35).  from_axis_angle, behind fromAxisAngle's JS path, is in
// fast_path_fallbacks.cpp.
#include <emscripten/emscripten.h>

#include <quatkit/axis_angle.hpp>
#include <quatkit/rotation_vector.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

extern "C" {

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
