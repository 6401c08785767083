// Raw exports: batch kernels over arrays in the wasm heap (pointers from JS), float and
// double, both component orders (0 = wxyz, 1 = xyzw).  Thin: each export is
// one call into core/include/quatkit/batch.hpp, then a finiteness scan of its
// output (batch_scan.hpp).  slerp_pairs is in batch_slerp.cpp.
#include <emscripten/emscripten.h>

#include <cstddef>

#include <quatkit/batch.hpp>

#include "batch_normalize.hpp"
#include "batch_scan.hpp"

using namespace quatkit_wasm;

// Each returns the status of its output (batch_scan.hpp).  `o` is the component order.
#define QUATKIT_ARRAY_OPS(T, suffix)                                                                         \
  EMSCRIPTEN_KEEPALIVE int qk_rotate_vectors_##suffix(const T* q, const T* in, T* out, std::size_t n, int o) { \
    const quatkit::quaternion<T> r = load(q, o);                                                             \
    return scanned(out, n, 3, [&](std::size_t i, std::size_t m) {                                            \
      quatkit::rotate_vectors(r, in + 3 * i, out + 3 * i, m);                                                \
    });                                                                                                      \
  }                                                                                                          \
  EMSCRIPTEN_KEEPALIVE int qk_rotate_vectors_each_##suffix(const T* q, const T* in, T* out, std::size_t n,   \
                                                           int o) {                                          \
    return scanned(out, n, 3, [&](std::size_t i, std::size_t m) {                                            \
      quatkit::rotate_vectors(q + 4 * i, in + 3 * i, out + 3 * i, m, order_of(o));                           \
    });                                                                                                      \
  }                                                                                                          \
  EMSCRIPTEN_KEEPALIVE int qk_multiply_pairs_##suffix(const T* a, const T* b, T* out, std::size_t n, int o) { \
    return scanned(out, n, 4, [&](std::size_t i, std::size_t m) {                                            \
      quatkit::multiply_pairs(a + 4 * i, b + 4 * i, out + 4 * i, m, order_of(o));                            \
    });                                                                                                      \
  }                                                                                                          \
  EMSCRIPTEN_KEEPALIVE int qk_normalize_##suffix(const T* in, T* out, std::size_t n, int o) {                \
    return scanned(out, n, 4, [&](std::size_t i, std::size_t m) {                                            \
      normalize_kernel(in + 4 * i, out + 4 * i, m, order_of(o));                                             \
    });                                                                                                      \
  }                                                                                                          \
  EMSCRIPTEN_KEEPALIVE int qk_to_mat3_##suffix(const T* q, T* out, std::size_t n, int o) {                   \
    return scanned(out, n, 9, [&](std::size_t i, std::size_t m) {                                            \
      quatkit::to_mat3(q + 4 * i, out + 9 * i, m, order_of(o));                                              \
    }, q);                                                                                                   \
  }                                                                                                          \
  EMSCRIPTEN_KEEPALIVE int qk_to_mat4_##suffix(const T* q, T* out, std::size_t n, int o) {                   \
    return scanned(out, n, 16, [&](std::size_t i, std::size_t m) {                                           \
      quatkit::to_mat4(q + 4 * i, out + 16 * i, m, order_of(o));                                             \
    }, q);                                                                                                   \
  }

extern "C" {
QUATKIT_ARRAY_OPS(float, f32)
QUATKIT_ARRAY_OPS(double, f64)
}
