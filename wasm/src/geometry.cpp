// Raw exports: angular distance, shortest arc, look rotation and swing–twist
// (quatkit/angular_distance.hpp, from_two_vectors.hpp, look_rotation.hpp,
// swing_twist.hpp).
#include <emscripten/emscripten.h>

#include <quatkit/angular_distance.hpp>
#include <quatkit/from_two_vectors.hpp>
#include <quatkit/look_rotation.hpp>
#include <quatkit/swing_twist.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

extern "C" {

EMSCRIPTEN_KEEPALIVE int qk_angular_distance(QUAT(a), QUAT(b)) { return store_result(qk::try_angular_distance(Q_(a), Q_(b))); }
EMSCRIPTEN_KEEPALIVE int qk_from_two_vectors(VEC(from), VEC(to)) { return store_result(qk::try_from_two_vectors(V_(from), V_(to))); }
/// forward_axis: 0 local −Z looks forward, 1 local +Z (the order of quatkit::look_forward).
EMSCRIPTEN_KEEPALIVE int qk_look_rotation(VEC(forward), VEC(up), int forward_axis) {
  return store_result(qk::try_look_rotation(V_(forward), V_(up), static_cast<qk::look_forward>(forward_axis)));
}
/// out: swing w x y z, then twist w x y z.
EMSCRIPTEN_KEEPALIVE int qk_swing_twist(QUAT(q), VEC(axis)) {
  const auto r = qk::try_decompose_swing_twist(Q_(q), V_(axis));
  if (!r) return fail(r.error());
  store(r->swing, 0);
  store(r->twist, 4);
  return 0;
}

}  // extern "C"
