// Raw exports over sets in the heap: the mean rotation (quatkit/mean.hpp)
// and Wahba's problem (align.hpp).  Quaternions are w x y z, vectors x y z,
// packed doubles (the layout of quatd / vec3d); `weights` may be null.
#include <emscripten/emscripten.h>

#include <cstddef>

#include <quatkit/align.hpp>
#include <quatkit/mean.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

static_assert(sizeof(Q) == 4 * sizeof(double) && sizeof(V) == 3 * sizeof(double), "packed doubles");

extern "C" {

EMSCRIPTEN_KEEPALIVE int qk_mean(const Q* quats, const double* weights, std::size_t n) {
  return store_result(qk::try_mean(quats, weights, n));
}
EMSCRIPTEN_KEEPALIVE int qk_align_vectors(const V* from, const V* to, const double* weights, std::size_t n) {
  return store_result(qk::try_align_vectors(from, to, weights, n));
}

}  // extern "C"
