// Raw export over sets in the heap: Wahba's problem (quatkit/align.hpp),
// vectors x y z as packed doubles (the layout of vec3d); `weights` may be
// null.  (The mean rotation is in surface.cpp.)
#include <emscripten/emscripten.h>

#include <cstddef>

#include <quatkit/align.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

static_assert(sizeof(V) == 3 * sizeof(double), "packed doubles");

extern "C" {

EMSCRIPTEN_KEEPALIVE int qk_align_vectors(const V* from, const V* to, const double* weights, std::size_t n) {
  return store_result(qk::try_align_vectors(from, to, weights, n));
}

}  // extern "C"
