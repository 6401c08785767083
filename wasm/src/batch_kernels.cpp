// Raw exports: the batch forms of conjugate, inverse, canonical,
// rotate_inverse (one quaternion per vector), angular_distance, from_mat3,
// from_euler, to_euler and the rotation vectors both ways over arrays in the
// wasm heap, through one export per scalar type that takes the kernel's
// number — element i is the core's double scalar function on element i, as
// quatkit/batch_algebra.hpp and batch_conversions.hpp define their kernels.
//
// Why loops of their own rather than those core kernels: the core's take
// radians and column-major matrices, and their float forms compute in float;
// these loops read each element in place in the data's own layout (xyzw or
// wxyz, row- or column-major, radians or degrees) and run float data through
// the double function, rounding each result once (at least as accurate as
// the float function, and the float instantiations and float libm — sinf,
// cosf, atan2f — stay out of the download).  conjugate, inverse, canonical
// and rotate_inverse widen and round in registers; the others, whose
// functions are not inlined, widen a float chunk of 64 elements into double
// scratch.  Built -O3 without vectorization (wasm/CMakeLists.txt): at -Oz
// the arithmetic kernels were 5-8 times slower, vectorized 0.25 KB gzipped
// larger for 2-3 ns per element.  The scalar functions they call are the -O3
// copies of src/scalar_functions_o3.cpp.  Figures and the designs measured
// before this one: bench/notes.md.
//
// rotate_vectors_inverse by one quaternion is batch.cpp's rotate_vectors by
// its conjugate, staged by JavaScript (rotate_inverse(q, v) is
// rotate(conjugate(q), v), bit for bit).
#include <emscripten/emscripten.h>

#include <array>
#include <cstddef>

#include <quatkit/angular_distance.hpp>
#include <quatkit/axis_angle.hpp>
#include <quatkit/euler.hpp>
#include <quatkit/from_matrix.hpp>
#include <quatkit/rotate.hpp>
#include <quatkit/rotation_vector.hpp>

#include "batch_scan.hpp"

using namespace quatkit_wasm;

namespace {

/// The kernels, by number (the rows of wasm/js/batch.js's `kernelTable`), and their strides: scalars
/// per element of a, of b (0: no b) and of the output.  A stride of 4 is a quaternion.
enum kernel : int {
  conjugate, inverse, canonical, rotate_vectors_inverse, angular_distance, from_mat3, from_euler, to_euler,
  from_rotation_vector, to_rotation_vector, kernel_count
};
constexpr std::size_t strides[kernel_count][3] = {{4, 0, 4}, {4, 0, 4}, {4, 0, 4}, {4, 3, 3}, {4, 4, 1},
                                                  {9, 0, 4}, {3, 0, 4}, {4, 0, 3}, {3, 0, 4}, {4, 0, 3}};

using quatd = quatkit::quaternion<double>;
using vec3d = quatkit::vec3<double>;

/// Quaternion i of p (float or double data) in xyzw (else wxyz) order, widened to double.  The
/// order picks the offsets once per loop (a branch per component made the loops larger and slower).
template <class T> quatd load_q(const T* p, std::size_t i, bool xyzw) noexcept {
  p += 4 * i;
  const std::size_t w = xyzw ? 3 : 0, x = xyzw ? 0 : 1;
  return quatd::from_wxyz(p[w], p[x], p[x + 1], p[x + 2]);
}
/// Stores q as quaternion i of p, each component rounded to T once.
template <class T> void store_q(T* p, std::size_t i, const quatd& q, bool xyzw) noexcept {
  p += 4 * i;
  const std::size_t w = xyzw ? 3 : 0, x = xyzw ? 0 : 1;
  p[w] = static_cast<T>(q.w);
  p[x] = static_cast<T>(q.x);
  p[x + 1] = static_cast<T>(q.y);
  p[x + 2] = static_cast<T>(q.z);
}
template <class T> void store_v(T* p, std::size_t i, double x, double y, double z) noexcept {
  p[3 * i] = static_cast<T>(x);
  p[3 * i + 1] = static_cast<T>(y);
  p[3 * i + 2] = static_cast<T>(z);
}

/// conjugate, inverse or canonical (k), and rotate_vectors_inverse, on n elements of T data:
/// each component widened to double in its register, the core's double function, each result
/// rounded to T once.  For float data that is the arithmetic of run_f32's scratch without its two
/// passes (f32 conjugate 8.7 -> 3.9 ns per element, bench/notes.md); conjugate and canonical only
/// change signs, so their float results are the float inputs' exactly.  Element i is read whole
/// before its result is written (in place works).
template <class T> void run_quaternions(int k, const T* a, T* out, std::size_t n, bool xyzw) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const quatd q = load_q(a, i, xyzw);
    store_q(out, i, k == conjugate ? quatkit::conjugate(q) : k == inverse ? quatkit::inverse(q) : quatkit::canonical(q), xyzw);
  }
}
template <class T> void run_rotate_inverse(const T* q, const T* v, T* out, std::size_t n, bool xyzw) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const vec3d r = quatkit::rotate_inverse(load_q(q, i, xyzw), vec3d{v[3 * i], v[3 * i + 1], v[3 * i + 2]});
    store_v(out, i, r.x, r.y, r.z);
  }
}

/// Kernel k on n elements of double data, element by element: the core's double scalar function on
/// each, read and written in the data's own layout.  Quaternions in xyzw order when
/// o & 1, else wxyz; matrices row-major when o & 2, else column-major; angles in degrees when o & 4
/// (the input angles of from_euler and from_rotation_vector, the output angles of angular_distance,
/// to_euler and to_rotation_vector; converted in double by the core's radians_from_degrees /
/// degrees_from_radians, as the single functions convert).  Element i is read whole before its
/// result is written: an output that is exactly an input works.  Not scanned.
void run(int k, const double* a, const double* b, double* out, std::size_t n, int o, int c) noexcept {
  const bool xyzw = (o & 1) != 0, rows = (o & 2) != 0;
  const double to_rad = (o & 4) != 0 ? quatkit::radians_from_degrees(1.0) : 1.0;  // x·1 is x: radians pass unchanged
  const double to_deg = (o & 4) != 0 ? quatkit::degrees_from_radians(1.0) : 1.0;
  const quatkit::euler_convention conv = quatkit::all_euler_conventions[static_cast<std::size_t>(c) % 24];
  switch (k) {
    case conjugate:
    case inverse:
    case canonical:
      return run_quaternions(k, a, out, n, xyzw);
    case rotate_vectors_inverse:
      return run_rotate_inverse(a, b, out, n, xyzw);
    case angular_distance:
      for (std::size_t i = 0; i < n; ++i) out[i] = quatkit::angular_distance(load_q(a, i, xyzw), load_q(b, i, xyzw)) * to_deg;
      return;
    case from_mat3:
      for (std::size_t i = 0; i < n; ++i) {
        quatkit::mat3<double> m;
        for (std::size_t j = 0; j < 9; ++j) m.m[j] = a[9 * i + (rows ? 3 * (j % 3) + j / 3 : j)];  // column-major m[j]
        store_q(out, i, quatkit::from_mat3(m), xyzw);
      }
      return;
    case from_euler:
      for (std::size_t i = 0; i < n; ++i) {
        const std::array<double, 3> e{a[3 * i] * to_rad, a[3 * i + 1] * to_rad, a[3 * i + 2] * to_rad};
        store_q(out, i, quatkit::from_euler(e, conv), xyzw);
      }
      return;
    case to_euler:
      for (std::size_t i = 0; i < n; ++i) {
        const std::array<double, 3> e = quatkit::to_euler(load_q(a, i, xyzw), conv).angles;
        store_v(out, i, e[0] * to_deg, e[1] * to_deg, e[2] * to_deg);
      }
      return;
    case from_rotation_vector:
      for (std::size_t i = 0; i < n; ++i) {
        const vec3d r{a[3 * i] * to_rad, a[3 * i + 1] * to_rad, a[3 * i + 2] * to_rad};
        store_q(out, i, quatkit::from_rotation_vector(r), xyzw);
      }
      return;
    default:
      for (std::size_t i = 0; i < n; ++i) {
        const vec3d r = quatkit::to_rotation_vector(load_q(a, i, xyzw));
        store_v(out, i, r.x * to_deg, r.y * to_deg, r.z * to_deg);
      }
      return;
  }
}

/// Float data: kernel k chunk by chunk through double scratch, each input widened once and each
/// result rounded once.
void run_f32(int k, const float* a, const float* b, float* out, std::size_t n, int o, int c) noexcept {
  if (k <= canonical) return run_quaternions(k, a, out, n, (o & 1) != 0);
  if (k == rotate_vectors_inverse) return run_rotate_inverse(a, b, out, n, (o & 1) != 0);
  const std::size_t sa = strides[k][0], sb = strides[k][1], so = strides[k][2];
  constexpr std::size_t chunk = 64;  // 8.7 KB of stack
  double wa[9 * chunk], wb[4 * chunk], wr[4 * chunk];
  for (std::size_t base = 0; base < n; base += chunk) {
    const std::size_t m = n - base < chunk ? n - base : chunk;
    for (std::size_t j = 0; j < sa * m; ++j) wa[j] = a[sa * base + j];
    for (std::size_t j = 0; j < sb * m; ++j) wb[j] = b[sb * base + j];
    run(k, wa, wb, wr, m, o, c);
    for (std::size_t j = 0; j < so * m; ++j) out[so * base + j] = static_cast<float>(wr[j]);
  }
}

}  // namespace

// (kernel, a, b, out, n, o, c): b is read only by rotate_vectors_inverse (the vectors) and the angular
// distance, c only by the Euler kernels; o is the component order, plus 2 for row-major matrices,
// plus 4 for angles in degrees.  Each returns the status of its output (batch_scan.hpp).
extern "C" {
EMSCRIPTEN_KEEPALIVE int qk_batch_kernel_f64(int k, const double* a, const double* b, double* out, std::size_t n, int o, int c) {
  if (k < 0 || k >= kernel_count) return 0;
  const std::size_t sa = strides[k][0], sb = strides[k][1], so = strides[k][2];
  return scanned(out, n, so, [&](std::size_t i, std::size_t m) { run(k, a + sa * i, b + sb * i, out + so * i, m, o, c); });
}
EMSCRIPTEN_KEEPALIVE int qk_batch_kernel_f32(int k, const float* a, const float* b, float* out, std::size_t n, int o, int c) {
  if (k < 0 || k >= kernel_count) return 0;
  const std::size_t sa = strides[k][0], sb = strides[k][1], so = strides[k][2];
  return scanned(out, n, so, [&](std::size_t i, std::size_t m) { run_f32(k, a + sa * i, b + sb * i, out + so * i, m, o, c); });
}
}
