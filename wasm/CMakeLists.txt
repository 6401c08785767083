# The WebAssembly module of the npm package, built with Emscripten
# (`emcmake cmake -S . -B build/wasm`).  Two builds of the same sources:
# quatkit_simd (-msimd128) and quatkit_scalar, chosen at load time by
# wasm/js/loader.js.  Everything lands in ${QUATKIT_WASM_DIST} — the package
# folder that package.json's "exports" and "files" point at — never in the
# source tree.
set(QUATKIT_WASM_DIST "${PROJECT_BINARY_DIR}/dist" CACHE PATH "Where the npm package's files are assembled")

# One source per area of the core; each holds the raw exports of that area
# (see src/scratch.hpp for the calling convention).  src/embind_surface.cpp
# holds what crosses through embind instead: text, enums, errors, the mean
# of an array — calls whose own work outweighs embind's 100–300 ns.
set(quatkit_wasm_sources
  src/algebra.cpp src/rotation.cpp src/matrices.cpp src/slerp.cpp src/squad.cpp src/exp_log.cpp
  src/euler.cpp src/geometry.cpp src/sets.cpp src/random.cpp src/integration.cpp src/batch.cpp
  src/embind_surface.cpp)
# The hot paths: single operations a frame calls thousands of times, and the
# batch kernels.  -O3 there (at -Oz a multiply takes 29 ns instead of 6, a
# batch multiply 31 ns per element instead of 3); everything else is built
# for size (-Oz, below), which the download is judged by.
set(quatkit_wasm_hot_sources src/algebra.cpp src/rotation.cpp src/slerp.cpp src/batch.cpp)
set(quatkit_wasm_cold_sources ${quatkit_wasm_sources})
list(REMOVE_ITEM quatkit_wasm_cold_sources ${quatkit_wasm_hot_sources})

# The JS layer (wasm/js/, one module per area of the API; see api.js) is
# bundled and minified into ${QUATKIT_WASM_DIST}/index.js by bundle.mjs.
set(quatkit_wasm_js
  index.js loader.js api.js bridge.js staging.js errors.js intrinsics.js validate.js heap_arrays.js
  algebra.js rotation.js matrices.js interpolation.js euler.js geometry.js sets.js random.js
  integration.js text.js batch.js)
find_program(QUATKIT_NODE NAMES node nodejs REQUIRED)
list(TRANSFORM quatkit_wasm_js PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/js/" OUTPUT_VARIABLE quatkit_wasm_js_paths)
file(MAKE_DIRECTORY "${QUATKIT_WASM_DIST}")
add_custom_command(
  OUTPUT "${QUATKIT_WASM_DIST}/index.js"
  COMMAND "${QUATKIT_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/bundle.mjs" "${CMAKE_CURRENT_SOURCE_DIR}/js" "${QUATKIT_WASM_DIST}"
  DEPENDS ${quatkit_wasm_js_paths} bundle.mjs
  COMMENT "Bundling wasm/js/ into ${QUATKIT_WASM_DIST}/index.js"
  VERBATIM)
add_custom_target(quatkit_wasm_js ALL DEPENDS "${QUATKIT_WASM_DIST}/index.js")
configure_file(quatkit.d.ts "${QUATKIT_WASM_DIST}/quatkit.d.ts" COPYONLY)

# Per source, after the build type's -O3.  (Not a target-wide -Oz: emcc keeps
# the size level of any -Oz it sees, so a later -O3 would not undo it.)
set_source_files_properties(${quatkit_wasm_hot_sources} PROPERTIES COMPILE_OPTIONS -O3)
set_source_files_properties(${quatkit_wasm_cold_sources} PROPERTIES COMPILE_OPTIONS -Oz)

foreach(flavour simd scalar)
  set(target quatkit_${flavour})
  add_executable(${target} ${quatkit_wasm_sources})
  target_link_libraries(${target} PRIVATE quatkit::quatkit)
  target_compile_features(${target} PRIVATE cxx_std_17)
  # No fast-math at any optimization level: results are the native build's.
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror -ffp-contract=off -fno-exceptions)
  if(flavour STREQUAL "simd")
    target_compile_options(${target} PRIVATE -msimd128)
    target_link_options(${target} PRIVATE -msimd128)
  endif()
  # -lembind (Emscripten >= 3.1.6; the older --bind is deprecated): embind's
  # glue costs some KB gzipped, affordable since text.hpp stopped pulling in
  # iostreams; the hot paths stay raw exports all the same.
  target_link_options(${target} PRIVATE
    -Oz -fno-exceptions -lembind
    -sMALLOC=emmalloc            # smaller than dlmalloc; the heap sees few, large allocations
    -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createModule
    -sENVIRONMENT=web            # the loader hands the module its bytes: no Node-only code
    -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=2097152 -sTOTAL_STACK=65536
    -sFILESYSTEM=0 -sDYNAMIC_EXECUTION=0 -sINCOMING_MODULE_JS_API=instantiateWasm,wasmBinary
    -sEXPORTED_FUNCTIONS=_malloc,_free
    -sEXPORTED_RUNTIME_METHODS=HEAPF32,HEAPF64,HEAPU8)
  set_target_properties(${target} PROPERTIES
    SUFFIX ".mjs"
    RUNTIME_OUTPUT_DIRECTORY "${QUATKIT_WASM_DIST}")
endforeach()
