/* Idea A of issue 11 (bench/notes.md): is a wasm call of an imported Math.sin
 * (the function itself, no JS wrapper) as fast as musl's sin compiled into
 * the module, and are its results JS's Math.sin bits?  Loops over each, and
 * apply() for the bit comparison; built and run by run.mjs. */
#include <math.h>
#define IMP(n) __attribute__((import_module("env"), import_name("m_" #n)))
IMP(sin) double js_sin(double);
IMP(cos) double js_cos(double);
IMP(atan2) double js_atan2(double, double);
IMP(exp) double js_exp(double);
IMP(log) double js_log(double);
__attribute__((export_name("loop_js_sin"))) double loop_js_sin(double x, double step, int n) { double s = 0; for (int i = 0; i < n; ++i) { s += js_sin(x); x += step; } return s; }
__attribute__((export_name("loop_musl_sin"))) double loop_musl_sin(double x, double step, int n) { double s = 0; for (int i = 0; i < n; ++i) { s += sin(x); x += step; } return s; }
__attribute__((export_name("loop_js_atan2"))) double loop_js_atan2(double x, double step, int n) { double s = 0; for (int i = 0; i < n; ++i) { s += js_atan2(x, 1.5 - x); x += step; } return s; }
__attribute__((export_name("loop_musl_atan2"))) double loop_musl_atan2(double x, double step, int n) { double s = 0; for (int i = 0; i < n; ++i) { s += atan2(x, 1.5 - x); x += step; } return s; }
__attribute__((export_name("loop_js_sincos"))) double loop_js_sincos(double x, double step, int n) { double s = 0; for (int i = 0; i < n; ++i) { s += js_sin(x) * js_cos(x); x += step; } return s; }
__attribute__((export_name("loop_musl_sincos"))) double loop_musl_sincos(double x, double step, int n) { double s = 0; for (int i = 0; i < n; ++i) { s += sin(x) * cos(x); x += step; } return s; }
static double buf_in[2 * 65536], buf_out[65536];
__attribute__((export_name("in_ptr"))) double* in_ptr(void) { return buf_in; }
__attribute__((export_name("out_ptr"))) double* out_ptr(void) { return buf_out; }
__attribute__((export_name("apply"))) void apply(int which, int n) {
  for (int i = 0; i < n; ++i) {
    double x = buf_in[2 * i], y = buf_in[2 * i + 1];
    switch (which) {
      case 0: buf_out[i] = js_sin(x); break;
      case 1: buf_out[i] = js_cos(x); break;
      case 2: buf_out[i] = js_atan2(x, y); break;
      case 3: buf_out[i] = js_exp(x); break;
      case 4: buf_out[i] = js_log(x); break;
      case 5: buf_out[i] = sin(x); break;
      case 6: buf_out[i] = cos(x); break;
      case 7: buf_out[i] = atan2(x, y); break;
      case 8: buf_out[i] = exp(x); break;
      case 9: buf_out[i] = log(x); break;
    }
  }
}
