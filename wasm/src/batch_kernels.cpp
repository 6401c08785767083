// Raw exports: the kernels of quatkit/batch_algebra.hpp and
// quatkit/batch_conversions.hpp over arrays in the wasm heap — conjugate,
// inverse, canonical, rotate_vectors_inverse (one quaternion per vector),
// angular_distance_pairs, from_mat3, from_euler, to_euler and the rotation
// vectors both ways — both component orders (0 = wxyz, 1 = xyzw), through
// one export per scalar type that takes the kernel's number.
//
// Built for the download (gzipped, the simd module: these kernels added
// 7.0 KB built as batch.cpp's are, 3.1 KB as -Oz exports of their own, now
// 1.9 KB): one loop, which copies each chunk of the inputs into double
// scratch in w x y z order (column-major; row-major matrices transposed on
// the way), runs the core's double kernel, copies the results back and scans
// them (batch_scan.hpp).  So only the wxyz, double instantiations exist, and
// float data runs the double kernels: element i is the double scalar
// function's result on the float inputs, rounded to float once (at least as
// accurate as the float function; the float instantiations and float libm —
// sinf, cosf, atanf, atan2f — are not in the module).  Built -O3 without
// vectorization (wasm/CMakeLists.txt): -Oz made it 0.1 KB smaller and the
// arithmetic kernels 5-8 times slower (conjugate 40 ns per element).
// rotate_vectors_inverse by one quaternion is batch.cpp's rotate_vectors by
// its conjugate, staged by JavaScript (rotate_inverse(q, v) is
// rotate(conjugate(q), v), bit for bit).
#include <emscripten/emscripten.h>

#include <cstddef>

#include <quatkit/batch_algebra.hpp>
#include <quatkit/batch_conversions.hpp>

#include "batch_scan.hpp"

using namespace quatkit_wasm;

namespace {

/// The kernels, by number (wasm/js/batch.js's `kernelOf`), and their strides: scalars per element of
/// a, of b (0: no b) and of the output.  A stride of 4 is a quaternion.
enum kernel : int {
  conjugate, inverse, canonical, rotate_vectors_inverse, angular_distance, from_mat3, from_euler, to_euler,
  from_rotation_vector, to_rotation_vector, kernel_count
};
constexpr std::size_t strides[kernel_count][3] = {{4, 0, 4}, {4, 0, 4}, {4, 0, 4}, {4, 3, 3}, {4, 4, 1},
                                                  {9, 0, 4}, {3, 0, 4}, {4, 0, 3}, {3, 0, 4}, {4, 0, 3}};

/// One double kernel on m elements, quaternions w x y z; c: the Euler convention's index in
/// quatkit::all_euler_conventions.
void run(int k, const double* a, const double* b, double* out, std::size_t m, int c) noexcept {
  constexpr component_order wxyz = component_order::wxyz;
  const quatkit::euler_convention conv = quatkit::all_euler_conventions[static_cast<std::size_t>(c) % 24];
  switch (k) {
    case conjugate: quatkit::conjugate(a, out, m, wxyz); return;
    case inverse: quatkit::inverse(a, out, m, wxyz); return;
    case canonical: quatkit::canonical(a, out, m, wxyz); return;
    case rotate_vectors_inverse: quatkit::rotate_vectors_inverse(a, b, out, m, wxyz); return;
    case angular_distance: quatkit::angular_distance_pairs(a, b, out, m, wxyz); return;
    case from_mat3: quatkit::from_mat3(a, out, m, wxyz); return;
    case from_euler: quatkit::from_euler(a, conv, out, m, wxyz); return;
    case to_euler: quatkit::to_euler(a, conv, out, m, wxyz); return;
    case from_rotation_vector: quatkit::from_rotation_vector(a, out, m, wxyz); return;
    default: quatkit::to_rotation_vector(a, out, m, wxyz); return;
  }
}

/// Copies `count` elements of `stride` scalars from `from` to `to`; quaternions (stride 4) of xyzw
/// data are turned around: into the scratch (`in`) from xyzw to wxyz, out of it back; row-major
/// matrices (stride 9, `rows`) are transposed into the scratch.
void copy(const double* from, double* to, std::size_t count, std::size_t stride, bool xyzw, bool in, bool rows = false) noexcept {
  for (std::size_t k = 0; k < stride * count; ++k) {
    std::size_t j = k;
    if (rows && stride == 9) j = k - k % 9 + 3 * (k % 3) + k % 9 / 3;
    if (xyzw && stride == 4) j = k - k % 4 + (in ? (k + 3) % 4 : (k + 1) % 4);
    to[k] = from[j];
  }
}

/// Kernel k over n elements of double data in order o (+ 2: row-major matrices), chunk by chunk: the
/// inputs copied into scratch in w x y z order, column-major, the kernel run, the results copied back
/// (wxyz, column-major data is the kernel's own: no copy).  All of a chunk is read before any of it is
/// written: an output that is exactly an input works.  Not scanned.
void kernel_chunks(int k, const double* a, const double* b, double* out, std::size_t n, int o, int c) noexcept {
  const std::size_t sa = strides[k][0], sb = strides[k][1], so = strides[k][2];
  const bool xyzw = order_of(o & 1) == component_order::xyzw, rows = (o & 2) != 0;
  if (!xyzw && !rows) return run(k, a, b, out, n, c);
  constexpr std::size_t chunk = 64;  // 8.7 KB of stack
  double wa[9 * chunk], wb[4 * chunk], wr[4 * chunk];
  for (std::size_t base = 0; base < n; base += chunk) {
    const std::size_t m = n - base < chunk ? n - base : chunk;
    copy(a + sa * base, wa, m, sa, xyzw, true, rows);
    copy(b + sb * base, wb, m, sb, xyzw, true);
    run(k, wa, wb, wr, m, c);
    copy(wr, out + so * base, m, so, xyzw, false);
  }
}

}  // namespace

// (kernel, a, b, out, n, o, c): b is read only by rotate_vectors_inverse (the vectors) and the angular
// distance, c only by the Euler kernels; o is the component order, plus 2 for row-major matrices.
// Each returns the status of its output (batch_scan.hpp).  Float data is widened to double chunk by
// chunk, and each result rounded back once.
extern "C" {
EMSCRIPTEN_KEEPALIVE int qk_batch_kernel_f64(int k, const double* a, const double* b, double* out, std::size_t n, int o, int c) {
  if (k < 0 || k >= kernel_count) return 0;
  const std::size_t sa = strides[k][0], sb = strides[k][1], so = strides[k][2];
  return scanned(out, n, so, [&](std::size_t i, std::size_t m) { kernel_chunks(k, a + sa * i, b + sb * i, out + so * i, m, o, c); });
}
EMSCRIPTEN_KEEPALIVE int qk_batch_kernel_f32(int k, const float* a, const float* b, float* out, std::size_t n, int o, int c) {
  if (k < 0 || k >= kernel_count) return 0;
  const std::size_t sa = strides[k][0], sb = strides[k][1], so = strides[k][2];
  return scanned(out, n, so, [&](std::size_t first, std::size_t count) {
    constexpr std::size_t chunk = 64;  // 8.7 KB of stack
    double wa[9 * chunk], wb[4 * chunk], wr[4 * chunk];
    for (std::size_t base = first; base < first + count; base += chunk) {
      const std::size_t m = first + count - base < chunk ? first + count - base : chunk;
      for (std::size_t j = 0; j < sa * m; ++j) wa[j] = a[sa * base + j];
      for (std::size_t j = 0; j < sb * m; ++j) wb[j] = b[sb * base + j];
      kernel_chunks(k, wa, wb, wr, m, o, c);
      for (std::size_t j = 0; j < so * m; ++j) out[so * base + j] = static_cast<float>(wr[j]);
    }
  });
}
}
