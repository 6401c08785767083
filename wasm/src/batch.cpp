// Raw exports: batch kernels over arrays in the wasm heap (pointers from JS), float and
// double, both component orders (0 = wxyz, 1 = xyzw).  Thin: each export is
// one call into core/include/quatkit/batch.hpp.
#include <emscripten/emscripten.h>

#include <cstddef>

#include <quatkit/batch.hpp>

using quatkit::component_order;

namespace {
component_order order_of(int order) noexcept { return order == 1 ? component_order::xyzw : component_order::wxyz; }
template <class T> quatkit::quaternion<T> load(const T* q, int order) noexcept {
  return order == 1 ? quatkit::quaternion<T>::from_xyzw(q[0], q[1], q[2], q[3])
                    : quatkit::quaternion<T>::from_wxyz(q[0], q[1], q[2], q[3]);
}
}  // namespace

#define QUATKIT_ARRAY_OPS(T, suffix)                                                                        \
  EMSCRIPTEN_KEEPALIVE void qk_rotate_vectors_##suffix(const T* q, const T* in, T* out, std::size_t n,      \
                                                       int order) {                                        \
    quatkit::rotate_vectors(load(q, order), in, out, n);                                                    \
  }                                                                                                         \
  EMSCRIPTEN_KEEPALIVE void qk_rotate_vectors_each_##suffix(const T* q, const T* in, T* out, std::size_t n, \
                                                            int order) {                                   \
    quatkit::rotate_vectors(q, in, out, n, order_of(order));                                                \
  }                                                                                                         \
  EMSCRIPTEN_KEEPALIVE void qk_multiply_pairs_##suffix(const T* a, const T* b, T* out, std::size_t n,       \
                                                       int order) {                                        \
    quatkit::multiply_pairs(a, b, out, n, order_of(order));                                                 \
  }                                                                                                         \
  EMSCRIPTEN_KEEPALIVE void qk_slerp_pairs_##suffix(const T* a, const T* b, T t, T* out, std::size_t n,     \
                                                    int order) {                                           \
    quatkit::slerp_pairs(a, b, t, out, n, order_of(order));                                                 \
  }                                                                                                         \
  EMSCRIPTEN_KEEPALIVE void qk_slerp_pairs_each_##suffix(const T* a, const T* b, const T* t, T* out,        \
                                                         std::size_t n, int order) {                       \
    quatkit::slerp_pairs(a, b, t, out, n, order_of(order));                                                 \
  }                                                                                                         \
  EMSCRIPTEN_KEEPALIVE void qk_normalize_##suffix(const T* in, T* out, std::size_t n, int order) {          \
    quatkit::normalize(in, out, n, order_of(order));                                                        \
  }                                                                                                         \
  EMSCRIPTEN_KEEPALIVE void qk_to_mat3_##suffix(const T* q, T* out, std::size_t n, int order) {             \
    quatkit::to_mat3(q, out, n, order_of(order));                                                           \
  }                                                                                                         \
  EMSCRIPTEN_KEEPALIVE void qk_to_mat4_##suffix(const T* q, T* out, std::size_t n, int order) {             \
    quatkit::to_mat4(q, out, n, order_of(order));                                                           \
  }

extern "C" {
QUATKIT_ARRAY_OPS(float, f32)
QUATKIT_ARRAY_OPS(double, f64)
}
