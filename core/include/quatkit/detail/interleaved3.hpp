// quatkit/detail/interleaved3.hpp — W interleaved records of 3 scalars
// (x y z x y z …, an array of vectors) moved into three registers of W lanes
// (x…, y…, z…) and back, two two-source shuffles per register, so that a
// kernel over an array of vectors computes W of them per instruction.
//
// Why: GCC vectorizes such loops itself, but at most 256 bits wide by default
// on AVX-512 machines (-mprefer-vector-width=256), where the vector rotation
// is bound by its shuffles; explicit vector types take the full width the
// target has (AVX-512: 16 floats, AVX: 8, SSE2 and WebAssembly: 4).  The
// arithmetic on the lanes is the caller's, so it stays the scalar function's.
// Clang, and GCC from 12 (__builtin_shufflevector); elsewhere
// QUATKIT_DETAIL_INTERLEAVED3 is undefined and the kernels keep their loops.
#pragma once

#if (defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 12)) && !defined(QUATKIT_NO_VECTOR_EXTENSIONS)
#define QUATKIT_DETAIL_INTERLEAVED3 1

#include <cstddef>
#include <cstring>
#include <utility>

namespace quatkit::detail {

#if defined(__AVX512F__)
constexpr std::size_t interleaved3_bytes = 64;
#elif defined(__AVX__)
constexpr std::size_t interleaved3_bytes = 32;
#else
constexpr std::size_t interleaved3_bytes = 16;
#endif

/// Lanes per register for scalar T.
template <class T> constexpr std::size_t interleaved3_width = interleaved3_bytes / sizeof(T);
template <class T> struct lanes3_of {
  typedef T type __attribute__((vector_size(interleaved3_bytes)));
};
/// One register of interleaved3_width<T> scalars.
template <class T> using lanes3 = typename lanes3_of<T>::type;

// Record i's component c is scalar 3i + c of the three registers (a, b, c)
// read as one array of 3W.  Gathering component c: first from (a, b), the
// scalars below 2W (others: any lane, 0), then from (that, c).
constexpr int gather_first(int w, int c, int i) { return 3 * i + c < 2 * w ? 3 * i + c : 0; }
constexpr int gather_second(int w, int c, int i) { return 3 * i + c < 2 * w ? i : w + 3 * i + c - 2 * w; }
// Scattering into register r, lane l (scalar f = rW + l, component f mod 3 of
// record f / 3): first x and y from (x, y), then z from (that, z).
constexpr int scatter_first(int w, int r, int l) {
  const int f = r * w + l;
  return f % 3 == 0 ? f / 3 : f % 3 == 1 ? w + f / 3 : 0;
}
constexpr int scatter_second(int w, int r, int l) {
  const int f = r * w + l;
  return f % 3 == 2 ? w + f / 3 : l;
}

// Registers by reference, never by value (GCC's -Wpsabi: a 32- or 64-byte
// vector argument has another ABI in a translation unit built without AVX).
template <int c, class V, std::size_t... i>
inline void gather_component(const V& a, const V& b, const V& cc, V& out, std::index_sequence<i...>) noexcept {
  constexpr int w = sizeof...(i);
  const V first = __builtin_shufflevector(a, b, gather_first(w, c, i)...);
  out = __builtin_shufflevector(first, cc, gather_second(w, c, i)...);
}
template <int r, class V, std::size_t... l>
inline void scatter_register(const V& x, const V& y, const V& z, V& out, std::index_sequence<l...>) noexcept {
  constexpr int w = sizeof...(l);
  const V first = __builtin_shufflevector(x, y, scatter_first(w, r, l)...);
  out = __builtin_shufflevector(first, z, scatter_second(w, r, l)...);
}

/// x, y, z of records p[0 .. 3W) (W = interleaved3_width<T>).
template <class T> inline void deinterleave3(const T* p, lanes3<T>& x, lanes3<T>& y, lanes3<T>& z) noexcept {
  using lanes = std::make_index_sequence<interleaved3_width<T>>;
  lanes3<T> a, b, c;
  std::memcpy(&a, p, sizeof a);
  std::memcpy(&b, p + interleaved3_width<T>, sizeof b);
  std::memcpy(&c, p + 2 * interleaved3_width<T>, sizeof c);
  gather_component<0>(a, b, c, x, lanes{});
  gather_component<1>(a, b, c, y, lanes{});
  gather_component<2>(a, b, c, z, lanes{});
}

/// Records p[0 .. 3W) from x, y, z.
template <class T> inline void interleave3(const lanes3<T>& x, const lanes3<T>& y, const lanes3<T>& z, T* p) noexcept {
  using lanes = std::make_index_sequence<interleaved3_width<T>>;
  lanes3<T> r0, r1, r2;
  scatter_register<0>(x, y, z, r0, lanes{});
  scatter_register<1>(x, y, z, r1, lanes{});
  scatter_register<2>(x, y, z, r2, lanes{});
  std::memcpy(p, &r0, sizeof r0);
  std::memcpy(p + interleaved3_width<T>, &r1, sizeof r1);
  std::memcpy(p + 2 * interleaved3_width<T>, &r2, sizeof r2);
}

}  // namespace quatkit::detail

#endif
