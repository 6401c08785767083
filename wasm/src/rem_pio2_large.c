/* musl's __rem_pio2_large (the argument reduction of sin, cos and tan for
 * |x| ≥ 2^20·π/2), compiled from Emscripten's own copy with the table of
 * 2/π that double and float need: its first 66 entries.  The libc's build
 * carries 690 (2.7 KB, incompressible), for the quad-precision long double
 * of wasm32, which quatkit never reduces; the code and the entries used are
 * the same, so every result is the libc's, bit for bit.  Linked before
 * libc.a, this definition keeps the libc's member out (wasm/CMakeLists.txt
 * adds it only where Emscripten's musl sources are found).
 *
 * The file included below is musl's (MIT license; see Emscripten's
 * system/lib/libc/musl/COPYRIGHT) and FreeBSD's before it (Sun Microsystems'
 * notice, which permits use "provided that this notice is preserved", is in it). */
#include <float.h>
#include <math.h>
#include <stdint.h>

/* The long double for which the table is sized: double's range. */
#undef LDBL_MAX_EXP
#define LDBL_MAX_EXP 1024
/* musl's internal libm.h: what the file needs of it (stdint, math) is above. */
#define _LIBM_H
int __rem_pio2_large(double *x, double *y, int e0, int nx, int prec);

#include "__rem_pio2_large.c"
