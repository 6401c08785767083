// quatkit/detail/lane_sqrt.hpp — correctly rounded square roots of a
// register of lanes (32 bytes: 8 floats or 4 doubles), for the batch kernels.
//
// Why: under GCC's default -fmath-errno, std::sqrt is a scalar sqrtss plus a
// branch to libm for a negative argument, so a loop calling it is never
// vectorized, and the kernels whose every element needs a root (normalize)
// were bound by the scalar divider (one root and one division per element).
// The x86 vector root instruction is the same IEEE operation, correctly
// rounded, lane for lane: results are bit-identical with std::sqrt.  x86 only
// (SSE2, x86-64's baseline, in two halves; AVX in one instruction); elsewhere
// QUATKIT_DETAIL_LANE_SQRT is undefined and the kernels keep their scalar loops
// (WebAssembly has no errno: clang's loops there need no help).
#pragma once

#if (defined(__GNUC__) || defined(__clang__)) && defined(__SSE2__) && !defined(QUATKIT_NO_VECTOR_EXTENSIONS)
#define QUATKIT_DETAIL_LANE_SQRT 1

#include <immintrin.h>

#include <cstddef>

namespace quatkit::detail {

template <class T> struct lanes_of;
template <> struct lanes_of<float> {
  typedef float type __attribute__((vector_size(32)));
};
template <> struct lanes_of<double> {
  typedef double type __attribute__((vector_size(32)));
};
/// 32 bytes of scalars; lane_count<T> of them.
template <class T> using lanes = typename lanes_of<T>::type;
template <class T> constexpr std::size_t lane_count = 32 / sizeof(T);

// By reference, as the registers of quaternion_register.hpp (-Wpsabi).
inline void lane_sqrt(const lanes<float>& x, lanes<float>& r) noexcept {
#if defined(__AVX__)
  r = reinterpret_cast<lanes<float>>(_mm256_sqrt_ps(reinterpret_cast<__m256>(x)));
#else
  const __m128 lo = _mm_sqrt_ps(__m128{x[0], x[1], x[2], x[3]}), hi = _mm_sqrt_ps(__m128{x[4], x[5], x[6], x[7]});
  r = lanes<float>{lo[0], lo[1], lo[2], lo[3], hi[0], hi[1], hi[2], hi[3]};
#endif
}
inline void lane_sqrt(const lanes<double>& x, lanes<double>& r) noexcept {
#if defined(__AVX__)
  r = reinterpret_cast<lanes<double>>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(x)));
#else
  const __m128d lo = _mm_sqrt_pd(__m128d{x[0], x[1]}), hi = _mm_sqrt_pd(__m128d{x[2], x[3]});
  r = lanes<double>{lo[0], lo[1], hi[0], hi[1]};
#endif
}

}  // namespace quatkit::detail

#endif
