// Raw exports: squad, Shoemake's spline through key rotations (quatkit/squad.hpp).
#include <emscripten/emscripten.h>

#include <cstddef>

#include <quatkit/squad.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

extern "C" {

EMSCRIPTEN_KEEPALIVE int qk_squad(QUAT(q1), QUAT(q2), QUAT(s1), QUAT(s2), double t) {
  return store_result(qk::try_squad(Q_(q1), Q_(q2), Q_(s1), Q_(s2), t));
}
EMSCRIPTEN_KEEPALIVE int qk_squad_control_point(QUAT(prev), QUAT(q), QUAT(next)) {
  return store_result(qk::try_squad_control_point(Q_(prev), Q_(q), Q_(next)));
}
/// keys: `count` quaternions, w x y z each, in the heap.
EMSCRIPTEN_KEEPALIVE int qk_squad_keys(const Q* keys, std::size_t count, std::size_t i, double t) {
  return store_result(qk::try_squad_keys(keys, count, i, t));
}
EMSCRIPTEN_KEEPALIVE void qk_make_sign_consistent(Q* keys, std::size_t count) { qk::make_sign_consistent(keys, count); }

}  // extern "C"
