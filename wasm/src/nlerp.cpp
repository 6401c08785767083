// Raw export: nlerp (quatkit/slerp.hpp).  Built for size: at -O3 it was 2 KB
// of code, and a call's time is the JS boundary's (bench/notes.md, issue 11).
// slerp's export, behind slerp's JS path, is in fast_path_fallbacks.cpp.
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

EMSCRIPTEN_KEEPALIVE int qk_nlerp(QUAT(a), QUAT(b), double t, int arc) { return store_result(qk::try_nlerp(Q_(a), Q_(b), t, arc_of(arc))); }

}  // extern "C"
