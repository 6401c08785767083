// Raw exports: integrating a constant angular velocity and its inverse
// (quatkit/integrate.hpp).  frame: 0 body, 1 world (quatkit::velocity_frame).
#include <emscripten/emscripten.h>

#include <quatkit/integrate.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

extern "C" {

EMSCRIPTEN_KEEPALIVE int qk_integrate(QUAT(q), VEC(omega), double dt, int frame) {
  return store_result(qk::try_integrate(Q_(q), V_(omega), dt, static_cast<qk::velocity_frame>(frame)));
}
EMSCRIPTEN_KEEPALIVE int qk_angular_velocity(QUAT(q0), QUAT(q1), double dt, int frame) {
  return store_result(qk::try_angular_velocity(Q_(q0), Q_(q1), dt, static_cast<qk::velocity_frame>(frame)));
}

}  // extern "C"
