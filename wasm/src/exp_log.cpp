// Raw exports: the quaternion exponential, logarithm and real power (quatkit/exp_log.hpp).
#include <emscripten/emscripten.h>

#include <quatkit/exp_log.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

extern "C" {

EMSCRIPTEN_KEEPALIVE int qk_exp(QUAT(q)) { return store_result(qk::try_exp(Q_(q))); }
EMSCRIPTEN_KEEPALIVE int qk_log(QUAT(q)) { return store_result(qk::try_log(Q_(q))); }
EMSCRIPTEN_KEEPALIVE int qk_pow(QUAT(q), double t) { return store_result(qk::try_pow(Q_(q), t)); }

}  // extern "C"
