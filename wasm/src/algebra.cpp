// Raw exports: the algebra of the reference sheet's sections 3–4
// (quatkit/algebra.hpp).  Quaternions arrive as four doubles w, x, y, z.
#include <emscripten/emscripten.h>

#include <quatkit/algebra.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

extern "C" {

EMSCRIPTEN_KEEPALIVE int qk_add(QUAT(a), QUAT(b)) { return store_finite(Q_(a) + Q_(b), "add: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_subtract(QUAT(a), QUAT(b)) { return store_finite(Q_(a) - Q_(b), "subtract: the result overflows"); }
EMSCRIPTEN_KEEPALIVE void qk_negate(QUAT(q)) { store(-Q_(q)); }
EMSCRIPTEN_KEEPALIVE int qk_scale(QUAT(q), double k) { return store_finite(k * Q_(q), "scale: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_divide(QUAT(q), double k) { return store_finite(Q_(q) / k, "divide: the result overflows"); }
/// Non-finite input gives a non-finite product, which the status reports.
EMSCRIPTEN_KEEPALIVE int qk_compose(QUAT(second), QUAT(first)) {
  return store_finite(qk::compose(Q_(second), Q_(first)), "compose: the result overflows");
}
EMSCRIPTEN_KEEPALIVE int qk_norm(QUAT(q)) { return store_finite(qk::norm(Q_(q)), "norm: the result overflows"); }
EMSCRIPTEN_KEEPALIVE int qk_squared_norm(QUAT(q)) {
  return store_finite(qk::squared_norm(Q_(q)), "squared_norm: the result overflows");
}
/// Non-finite input gives a non-finite result: the status reports it (the hot path checks only types).
/// tol NaN: the core's default tolerance.
EMSCRIPTEN_KEEPALIVE int qk_is_unit(QUAT(q), double tol) { return tol == tol ? qk::is_unit(Q_(q), tol) : qk::is_unit(Q_(q)); }
EMSCRIPTEN_KEEPALIVE int qk_approx_equal(QUAT(a), QUAT(b), double tol) { return qk::approx_equal(Q_(a), Q_(b), tol); }
EMSCRIPTEN_KEEPALIVE int qk_same_rotation(QUAT(a), QUAT(b), double tol) { return qk::same_rotation(Q_(a), Q_(b), tol); }
EMSCRIPTEN_KEEPALIVE void qk_canonical(QUAT(q)) { store(qk::canonical(Q_(q))); }

}  // extern "C"
