// quatkit/detail/prefetch.hpp — asking for a cache line before a loop reaches it.
//
// Why: multiply_pairs over doubles reads two arrays and writes a third, 32
// bytes per element each, with little arithmetic between; at 10⁶ elements
// (96 MB, beyond the private caches) the hardware prefetchers alone left it
// waiting on memory (5.3 ns per element against GLM's 4.5, bench/notes.md).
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

/// How far ahead a streaming loop over 32-byte records asks for its lines: 64
/// records, 2 KiB of each array (measured best of 32, 64 and 128 elements at
/// 10⁶, and no slower at 1,000, where every line is already in L1).
constexpr std::size_t prefetch_records_ahead = 64;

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

}  // namespace quatkit::detail
