// quatkit/detail/prefetch.hpp — asking for a cache line before a loop reaches it.
//
// Why: multiply_pairs over doubles reads two arrays and writes a third, 32
// bytes per element each, with little arithmetic between; at 10⁶ elements
// (96 MB, beyond the private caches) the hardware prefetchers alone left it
// waiting on memory (5.3 ns per element against GLM's 4.5, bench/notes.md).
// The streaming kernels of batch.hpp (multiply_pairs, rotate_vectors by one
// quaternion, to_mat3) run their loops through prefetching_steps below.
// A prefetch is only a hint: it never faults, changes no value, and is one
// instruction per cache line.  Elsewhere than GCC and Clang it does nothing.
#pragma once

#include <cstddef>

namespace quatkit::detail {

/// Whether the target has prefetch instructions: not WebAssembly, where the
/// builtin compiles to nothing and the loop around it would only add bytes
/// to the download.
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__wasm__)
constexpr bool prefetch_available = true;
#else
constexpr bool prefetch_available = false;
#endif

/// How far ahead a streaming loop asks for its lines: 2 KiB of its first
/// array, 64 records of 32 bytes (for multiply_pairs over doubles, measured
/// best of 32, 64 and 128 elements at 10⁶, and no slower at 1,000, where
/// every line is already in L1).
constexpr std::size_t prefetch_bytes_ahead = 2048;
constexpr std::size_t prefetch_records_ahead = prefetch_bytes_ahead / 32;

/// What the line will be used for: a write asks for it in the exclusive state
/// (x86 prefetchw where the target has it), saving the later upgrade.
enum class prefetch_for { read, write };

/// Asks for the cache line at p.  p must point into an object (the hint
/// itself would not fault past it, but the pointer arithmetic would be undefined).
template <prefetch_for use> inline void prefetch(const void* p) noexcept {
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p, use == prefetch_for::write ? 1 : 0, 3);
#else
  (void)p;
#endif
}

/// One array a streaming loop walks: record i starts record_bytes * i bytes
/// after base, and is read or written.
template <prefetch_for use> struct prefetch_stream {
  const void* base;
  std::size_t record_bytes;
};
template <prefetch_for use, class T>
constexpr prefetch_stream<use> stream_of(const T* base, std::size_t scalars_per_record) noexcept {
  return {base, scalars_per_record * sizeof(T)};
}

/// Asks for every line of records [first, first + count) of s (one hint per
/// 64 bytes: consecutive calls leave no line out).
template <prefetch_for use>
inline void prefetch_records(const prefetch_stream<use>& s, std::size_t first, std::size_t count) noexcept {
  const char* p = static_cast<const char*>(s.base) + s.record_bytes * first;
  for (std::size_t offset = 0; offset < s.record_bytes * count; offset += 64) prefetch<use>(p + offset);
}

/// The prefetching part of a streaming loop: calls step_body(i) for i = 0,
/// step, 2 step, … (step_body does records [i, i + step)) while records
/// [i + ahead, i + ahead + step) of every stream still exist, asking for
/// those first, and returns the first index it left undone, for the caller's
/// own loop to finish without hints, so no pointer leaves the arrays.  Off
/// (returns 0) where the target has no prefetch.
template <std::size_t step, std::size_t ahead = prefetch_records_ahead, class StepBody, class... Streams>
inline std::size_t prefetching_steps(std::size_t n, StepBody step_body, const Streams&... streams) noexcept {
  std::size_t i = 0;
  if constexpr (prefetch_available)
    for (; n >= ahead + step && i <= n - (ahead + step); i += step) {
      (prefetch_records(streams, i + ahead, step), ...);
      step_body(i);
    }
  return i;
}

}  // namespace quatkit::detail
