// Raw exports: rotating vectors (quatkit/rotate.hpp), built at -O3 (rotate's
// own export is in fast_path_fallbacks.cpp, axis–angle's in axis_angle.cpp).
#include <emscripten/emscripten.h>

#include <quatkit/rotate.hpp>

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

}  // extern "C"
