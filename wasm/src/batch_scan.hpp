// The output scan that every batch export of batch.cpp and batch_slerp.cpp
// runs after its kernel (no silent NaN reaches JavaScript), and the loads
// they share.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include <quatkit/batch.hpp>

#include "scratch.hpp"

namespace quatkit_wasm {

using quatkit::component_order;

inline component_order order_of(int order) noexcept { return order == 1 ? component_order::xyzw : component_order::wxyz; }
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
// index in out[0].  (Only the output, chunk by chunk while it is in cache:
// one cheap pass, and an input that does not reach the result, as b at
// t = 0 in slerp, is not an error.)

/// The index of the first element (of `stride` scalars) with a NaN or
/// infinite component, or −1.  The common all-finite case is one pass of
/// integer operations that vectorize (an exponent field of all ones, tested
/// without a branch or a float compare: ((bits & e) ^ e) − 1 has its top bit
/// set exactly when the field is all ones), then the exact search only where
/// that found something.
/// Out of line: one copy per type for all the batch exports (inlined into
/// each, the copies were 1.3 KB of the gzipped .wasm).
template <class T> __attribute__((noinline)) long first_non_finite(const T* p, std::size_t n, std::size_t stride) noexcept {
  using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  constexpr U exponent = sizeof(T) == 4 ? U(0x7F800000u) : U(0x7FF0000000000000ull);
  constexpr int top = 8 * sizeof(T) - 1;
  const std::size_t total = n * stride;
  U bad = 0;
  for (std::size_t i = 0; i < total; ++i) {
    U bits;
    std::memcpy(&bits, p + i, sizeof bits);
    bad |= (((bits & exponent) ^ exponent) - 1) >> top;
  }
  if (bad == 0) return -1;
  for (std::size_t i = 0; i < total; ++i)
    if (!(p[i] - p[i] == 0)) return static_cast<long>(i / stride);
  return -1;
}

/// True when some |pᵢ| (of `total` scalars) exceeds `bound` or is not
/// finite: one vectorizing pass of integer operations on the magnitude bits
/// (b − a has its top bit set exactly when a > b, both below 2^(bits−1)).
template <class T> bool any_above(const T* p, std::size_t total, T bound) noexcept {
  using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  constexpr U magnitude = ~(U(1) << (8 * sizeof(T) - 1));
  constexpr int top = 8 * sizeof(T) - 1;
  U limit;
  std::memcpy(&limit, &bound, sizeof limit);
  U bad = 0;
  for (std::size_t i = 0; i < total; ++i) {
    U bits;
    std::memcpy(&bits, p + i, sizeof bits);
    bad |= (limit - (bits & magnitude)) >> top;
  }
  return bad != 0;
}

/// Runs `kernel(first, count)` over [0, n) in chunks and scans each chunk's
/// output (`stride` scalars per element) while it is still in cache; the
/// status above, stopping at the first chunk with a non-finite result.
/// `quats`, when given, are the kernel's only input (to_mat3, to_mat4, whose
/// output is 2¼ or 4 times larger): with every |component| at most √max / 4,
/// well inside the arithmetic's domain, the output is finite and is not scanned.
template <class T, class Kernel>
int scanned(T* out, std::size_t n, std::size_t stride, Kernel kernel, const T* quats = nullptr) noexcept {
  constexpr std::size_t chunk = 512;  // a multiple of slerp_pairs's block
  const T safe = std::sqrt(std::numeric_limits<T>::max()) / 4;
  for (std::size_t base = 0; base < n; base += chunk) {
    const std::size_t m = n - base < chunk ? n - base : chunk;
    const bool check = quats == nullptr || any_above(quats + 4 * base, 4 * m, safe);
    kernel(base, m);
    if (!check) continue;
    const long i = first_non_finite(out + stride * base, m, stride);
    if (i >= 0) {
      quatkit_wasm::out[0] = static_cast<double>(base + static_cast<std::size_t>(i));
      return 1;
    }
  }
  return 0;
}

}  // namespace quatkit_wasm
