// Raw exports: batch kernels over arrays in the wasm heap (pointers from JS), float and
// double, both component orders (0 = wxyz, 1 = xyzw).  Thin: each export is
// one call into core/include/quatkit/batch.hpp, then a finiteness scan of its output.
#include <emscripten/emscripten.h>

#include <cstddef>

#include <quatkit/batch.hpp>

#include "scratch.hpp"

using quatkit::component_order;

namespace {
component_order order_of(int order) noexcept { return order == 1 ? component_order::xyzw : component_order::wxyz; }
template <class T> quatkit::quaternion<T> load(const T* q, int order) noexcept {
  return order == 1 ? quatkit::quaternion<T>::from_xyzw(q[0], q[1], q[2], q[3])
                    : quatkit::quaternion<T>::from_wxyz(q[0], q[1], q[2], q[3]);
}

// The package's policy for NaN, ∞ and overflow in batches is the scalar
// functions' (which throw): after the kernel, the output is scanned, and an
// element whose result is not finite — a NaN or ∞ among its inputs that
// reaches it, a number a float kernel cannot hold (a `q` or `t` beyond the
// float range arrives as ±inf), or a finite input whose result overflows
// (the raw arithmetic of multiply_pairs, to_mat3, to_mat4, rotate_vectors;
// see the README's error section) — is reported, instead of handing
// JavaScript a silent NaN.  Status: 0, or 1 with the first such element's
// index in out[0].  (Only the output: it costs one pass, and an input that
// does not reach the result, as b at t = 0 in slerp, is not an error.)

/// The index of the first element (of `stride` scalars) with a NaN or
/// infinite component, or −1.  Block-wise, with an OR that vectorizes, so
/// the common all-finite case costs a fraction of any kernel.
template <class T> long first_non_finite(const T* p, std::size_t n, std::size_t stride) noexcept {
  constexpr std::size_t block = 1024;
  const std::size_t total = n * stride;
  for (std::size_t base = 0; base < total; base += block) {
    const std::size_t end = total - base < block ? total : base + block;
    int bad = 0;
    for (std::size_t i = base; i < end; ++i) bad |= !(p[i] - p[i] == 0);
    if (bad == 0) continue;
    for (std::size_t i = base; i < end; ++i)
      if (!(p[i] - p[i] == 0)) return static_cast<long>(i / stride);
  }
  return -1;
}

/// The status of a kernel's output (above).
template <class T> int check_output(const T* p, std::size_t n, std::size_t stride) noexcept {
  const long i = first_non_finite(p, n, stride);
  if (i < 0) return 0;
  quatkit_wasm::out[0] = static_cast<double>(i);
  return 1;
}
}  // namespace

// Each returns the status of its output (above).
#define QUATKIT_ARRAY_OPS(T, suffix)                                                                        \
  EMSCRIPTEN_KEEPALIVE int qk_rotate_vectors_##suffix(const T* q, const T* in, T* out, std::size_t n,       \
                                                      int order) {                                         \
    quatkit::rotate_vectors(load(q, order), in, out, n);                                                    \
    return check_output(out, n, 3);                                                                         \
  }                                                                                                         \
  EMSCRIPTEN_KEEPALIVE int qk_rotate_vectors_each_##suffix(const T* q, const T* in, T* out, std::size_t n,  \
                                                           int order) {                                    \
    quatkit::rotate_vectors(q, in, out, n, order_of(order));                                                \
    return check_output(out, n, 3);                                                                         \
  }                                                                                                         \
  EMSCRIPTEN_KEEPALIVE int qk_multiply_pairs_##suffix(const T* a, const T* b, T* out, std::size_t n,        \
                                                      int order) {                                         \
    quatkit::multiply_pairs(a, b, out, n, order_of(order));                                                 \
    return check_output(out, n, 4);                                                                         \
  }                                                                                                         \
  EMSCRIPTEN_KEEPALIVE int qk_slerp_pairs_##suffix(const T* a, const T* b, T t, T* out, std::size_t n,      \
                                                   int order) {                                            \
    quatkit::slerp_pairs(a, b, t, out, n, order_of(order));                                                 \
    return check_output(out, n, 4);                                                                         \
  }                                                                                                         \
  EMSCRIPTEN_KEEPALIVE int qk_slerp_pairs_each_##suffix(const T* a, const T* b, const T* t, T* out,         \
                                                        std::size_t n, int order) {                        \
    quatkit::slerp_pairs(a, b, t, out, n, order_of(order));                                                 \
    return check_output(out, n, 4);                                                                         \
  }                                                                                                         \
  EMSCRIPTEN_KEEPALIVE int qk_normalize_##suffix(const T* in, T* out, std::size_t n, int order) {           \
    quatkit::normalize(in, out, n, order_of(order));                                                        \
    return check_output(out, n, 4);                                                                         \
  }                                                                                                         \
  EMSCRIPTEN_KEEPALIVE int qk_to_mat3_##suffix(const T* q, T* out, std::size_t n, int order) {              \
    quatkit::to_mat3(q, out, n, order_of(order));                                                           \
    return check_output(out, n, 9);                                                                         \
  }                                                                                                         \
  EMSCRIPTEN_KEEPALIVE int qk_to_mat4_##suffix(const T* q, T* out, std::size_t n, int order) {              \
    quatkit::to_mat4(q, out, n, order_of(order));                                                           \
    return check_output(out, n, 16);                                                                        \
  }

extern "C" {
QUATKIT_ARRAY_OPS(float, f32)
QUATKIT_ARRAY_OPS(double, f64)
}
