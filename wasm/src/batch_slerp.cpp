// Raw exports: slerp_pairs over arrays in the wasm heap (pointers from JS),
// float and double, both component orders (0 = wxyz, 1 = xyzw), one t or
// one per pair.  As batch.cpp (one core call, then the output scan), and
// built as it is (wasm/CMakeLists.txt).
#include <emscripten/emscripten.h>

#include <cstddef>

#include <quatkit/batch.hpp>

#include "batch_scan.hpp"

using namespace quatkit_wasm;

// Each returns the status of its output (batch_scan.hpp).  `o` is the component order.
#define QUATKIT_SLERP_OPS(T, suffix)                                                                         \
  EMSCRIPTEN_KEEPALIVE int qk_slerp_pairs_##suffix(const T* a, const T* b, T t, T* out, std::size_t n,       \
                                                   int o) {                                                  \
    return scanned(out, n, 4, [&](std::size_t i, std::size_t m) {                                            \
      quatkit::slerp_pairs(a + 4 * i, b + 4 * i, t, out + 4 * i, m, order_of(o));                            \
    });                                                                                                      \
  }                                                                                                          \
  EMSCRIPTEN_KEEPALIVE int qk_slerp_pairs_each_##suffix(const T* a, const T* b, const T* t, T* out,          \
                                                        std::size_t n, int o) {                              \
    return scanned(out, n, 4, [&](std::size_t i, std::size_t m) {                                            \
      quatkit::slerp_pairs(a + 4 * i, b + 4 * i, t + i, out + 4 * i, m, order_of(o));                        \
    });                                                                                                      \
  }

extern "C" {
QUATKIT_SLERP_OPS(float, f32)
QUATKIT_SLERP_OPS(double, f64)
}
