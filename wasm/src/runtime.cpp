// The raw exports every module of the package has (the main one, quatkit/rigid's
// and quatkit/motion's; wasm/CMakeLists.txt links this file into each): the
// output area, the last error by name, the enum values the JS layer hands
// over, the heap statistics, the build's name, and degrees <-> radians (bridge.js).  wasm/js/surface.js reads
// them (module.lastError, module.ComponentOrder, module.heapBytes, module.buildName).
#include <emscripten/emscripten.h>
#include <emscripten/emmalloc.h>

#include <quatkit/axis_angle.hpp>
#include <quatkit/batch.hpp>
#include <quatkit/result.hpp>
#include <quatkit/text.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

extern "C" {

/// The output area results are read from (scratch.hpp).
EMSCRIPTEN_KEEPALIVE double* qk_out() { return out; }

/// Which module this is (wasm/CMakeLists.txt's id: the main one, quatkit/rigid's
/// or quatkit/motion's).  The loader asks bytes handed to it as `wasmBinary`:
/// the export names are minified, so one module's glue would run another's.
EMSCRIPTEN_KEEPALIVE double qk_module_id() { return QUATKIT_WASM_MODULE_ID; }

/// The error of the last export that failed (its status was 1 + errc): its
/// code's name ("parse_error"), its message, its position (out[0]).
EMSCRIPTEN_KEEPALIVE const char* qk_last_error_code() { return qk::to_string(last_error_code); }
EMSCRIPTEN_KEEPALIVE const char* qk_last_error_message() { return last_error_message; }
EMSCRIPTEN_KEEPALIVE double qk_last_error_position() { return static_cast<double>(last_error_position); }

/// The values of the enums the JS layer passes (out: notation sheet,
/// hamilton, array_wxyz; component_order wxyz, xyzw).
EMSCRIPTEN_KEEPALIVE void qk_enum_values() {
  store(static_cast<double>(qk::notation::sheet), 0);
  store(static_cast<double>(qk::notation::hamilton), 1);
  store(static_cast<double>(qk::notation::array_wxyz), 2);
  store(static_cast<double>(qk::component_order::wxyz), 3);
  store(static_cast<double>(qk::component_order::xyzw), 4);
}

/// Bytes allocated by malloc and not yet freed (emmalloc's region headers
/// included): what a leak would make grow, unlike the memory's size, which
/// only ever grows.
EMSCRIPTEN_KEEPALIVE double qk_heap_bytes() {
  return static_cast<double>(emmalloc_dynamic_heap_size() - emmalloc_free_dynamic_memory());
}

/// Which build this binary is, "simd" (-msimd128) or "scalar": the JS layer
/// reports it as qk.build, whichever glue loaded it.
EMSCRIPTEN_KEEPALIVE const char* qk_build_name() {
#ifdef __wasm_simd128__
  return "simd";
#else
  return "scalar";
#endif
}

/// Degrees <-> radians (quatkit/axis_angle.hpp): the JS layer's radiansFromDegrees,
/// degreesFromRadians and every `{ degrees: true }`.  The result is returned, not stored.
EMSCRIPTEN_KEEPALIVE double qk_radians_from_degrees(double degrees) { return qk::radians_from_degrees(degrees); }
EMSCRIPTEN_KEEPALIVE double qk_degrees_from_radians(double radians) { return qk::degrees_from_radians(radians); }

}  // extern "C"
