// Raw exports behind the JS layer's fast paths: multiply, dot, conjugate,
// inverse, normalize (wasm/js/algebra.js), rotate, from_axis_angle
// (rotation.js), slerp and nlerp (slerp_path.js) compute their common path in JS,
// the core's formulas transcribed, and call these only for the rest — a
// rescaling path, a zero input, an error — and tests/wasm/js_path_identity
// compares the two on 10⁶ inputs.  Rarely called, so built for size (-Oz,
// as every source not listed hot in wasm/CMakeLists.txt).
#include <emscripten/emscripten.h>

#include <quatkit/algebra.hpp>
#include <quatkit/axis_angle.hpp>
#include <quatkit/rotate.hpp>
#include <quatkit/slerp.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

extern "C" {

EMSCRIPTEN_KEEPALIVE int qk_multiply(QUAT(a), QUAT(b)) { return store_finite(Q_(a) * Q_(b), "multiply: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_dot(QUAT(a), QUAT(b)) { return store_finite(qk::dot(Q_(a), Q_(b)), "dot: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_conjugate(QUAT(q)) { return store_finite(qk::conjugate(Q_(q)), "conjugate: q has a NaN or infinite component"); }
EMSCRIPTEN_KEEPALIVE int qk_inverse(QUAT(q)) { return store_result(qk::try_inverse(Q_(q))); }
EMSCRIPTEN_KEEPALIVE int qk_normalize(QUAT(q)) { return store_result(qk::try_normalized(Q_(q))); }

/// A non-finite q gives a non-finite result (every component of q reaches it), which the status reports.
EMSCRIPTEN_KEEPALIVE int qk_rotate(QUAT(q), VEC(v)) { return store_finite(qk::rotate(Q_(q), V_(v)), "rotate: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_from_axis_angle(VEC(axis), double angle) {
  return store_result(qk::try_from_axis_angle(V_(axis), angle));
}

/// arc: 0 shortest, 1 longest, 2 as_given (the order of quatkit::arc).
EMSCRIPTEN_KEEPALIVE int qk_slerp(QUAT(a), QUAT(b), double t, int arc) {
  return store_result(qk::try_slerp(Q_(a), Q_(b), t, static_cast<qk::arc>(arc)));
}
EMSCRIPTEN_KEEPALIVE int qk_nlerp(QUAT(a), QUAT(b), double t, int arc) {
  return store_result(qk::try_nlerp(Q_(a), Q_(b), t, static_cast<qk::arc>(arc)));
}

}  // extern "C"
