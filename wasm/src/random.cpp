// Raw export: uniformly random rotations (quatkit/random.hpp).  The three
// uniform numbers come from JavaScript (Math.random or the caller's generator).
#include <emscripten/emscripten.h>

#include <quatkit/random.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;

extern "C" {

EMSCRIPTEN_KEEPALIVE void qk_random_rotation(double u1, double u2, double u3) { store(quatkit::random_rotation(u1, u2, u3)); }

}  // extern "C"
