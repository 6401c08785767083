/* memcpy for the wasm modules: 8 bytes at a time when both pointers and the
 * size are multiples of 8 (every copy of doubles, matrices and quaternions
 * the compiler emits as a memcpy call: a mat3<double> is 72 bytes, past its
 * inline limit of 64), else byte by byte.  Linked in place of libc's, which
 * an -Oz link makes a byte loop: 72 bytes took ~60 ns, a from_mat3 of a
 * batch 200 ns an element (bench/notes.md).  Large copies are rare here (the
 * JS layer moves typed arrays itself). */
#include <stddef.h>
#include <stdint.h>

void* memcpy(void* restrict dest, const void* restrict src, size_t n) {
  unsigned char* d = dest;
  const unsigned char* s = src;
  if (((n | (uintptr_t)d | (uintptr_t)s) & 7) == 0) {
#pragma clang loop unroll(disable)
    for (; n != 0; n -= 8, d += 8, s += 8) *(uint64_t*)d = *(const uint64_t*)s;
    return dest;
  }
#pragma clang loop unroll(disable)
  while (n--) *d++ = *s++;
  return dest;
}
