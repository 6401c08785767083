// Raw exports: slerp and nlerp (quatkit/slerp.hpp).
#include <emscripten/emscripten.h>

#include <quatkit/slerp.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

namespace {
/// 0 shortest, 1 longest, 2 as_given (the order of quatkit::arc).
qk::arc arc_of(int which) noexcept { return static_cast<qk::arc>(which); }
}  // namespace

extern "C" {

EMSCRIPTEN_KEEPALIVE int qk_slerp(QUAT(a), QUAT(b), double t, int arc) { return store_result(qk::try_slerp(Q_(a), Q_(b), t, arc_of(arc))); }
EMSCRIPTEN_KEEPALIVE int qk_nlerp(QUAT(a), QUAT(b), double t, int arc) { return store_result(qk::try_nlerp(Q_(a), Q_(b), t, arc_of(arc))); }

}  // extern "C"
