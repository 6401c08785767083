/* libm's transcendental functions of the wasm modules: the JS engine's Math.
 *
 * Each is defined here, so musl's archive members (and their tables, and the
 * argument reduction of huge angles) are not linked: 6.6 KB gzipped less in
 * the main module, 5.3 and 6.4 in quatkit/rigid's and quatkit/motion's.  Each calls the Math function itself, which js_math.lib.js
 * hands the module as the import (no JS wrapper), so a JS transcription of a
 * core formula calling Math.* gets the wasm's bits by construction, in every
 * engine (wasm/js/rotation.js's fromAxisAngle, slerp_path.js).  Speed
 * (bench/math_imports, bench/notes.md): Node 20's V8 compiles such a call to
 * the routine of JS's Math.sin with no JS transition (--wasm-math-intrinsics),
 * as fast as musl's compiled code or faster; Chromium 156's V8 does not, and
 * a call there costs about 3x musl's (15-18 ns against 6).
 * The float forms round the double result once: at least as accurate as
 * musl's sinf & co.
 *
 * Not here: sqrt, fabs, fma, floor … (wasm instructions or exact), hypot and
 * fmod (arithmetic, musl's), pow (not used).  Native C++ builds use the
 * platform's libm; the wasm's transcendental results are the engine's.
 */
#define QK_MATH_IMPORT(name) __attribute__((import_module("env"), import_name(name)))

QK_MATH_IMPORT("qk_math_sin") double qk_math_sin(double);
QK_MATH_IMPORT("qk_math_cos") double qk_math_cos(double);
QK_MATH_IMPORT("qk_math_atan2") double qk_math_atan2(double, double);
QK_MATH_IMPORT("qk_math_exp") double qk_math_exp(double);
QK_MATH_IMPORT("qk_math_log") double qk_math_log(double);

double sin(double x) { return qk_math_sin(x); }
double cos(double x) { return qk_math_cos(x); }
double atan2(double y, double x) { return qk_math_atan2(y, x); }
double exp(double x) { return qk_math_exp(x); }
double log(double x) { return qk_math_log(x); }

float sinf(float x) { return (float)qk_math_sin(x); }
float cosf(float x) { return (float)qk_math_cos(x); }
float atan2f(float y, float x) { return (float)qk_math_atan2(y, x); }
float expf(float x) { return (float)qk_math_exp(x); }
float logf(float x) { return (float)qk_math_log(x); }
