# The WebAssembly module of the npm package, built with Emscripten
# (`emcmake cmake -S . -B build/wasm`).  Two builds of the same sources:
# quatkit_simd (-msimd128) and quatkit_scalar, chosen at load time by
# wasm/js/loader.js.  Everything lands in ${QUATKIT_WASM_DIST} — the package
# folder that package.json's "exports" and "files" point at — never in the
# source tree.
set(QUATKIT_WASM_DIST "${PROJECT_BINARY_DIR}/dist" CACHE PATH "Where the npm package's files are assembled")

# Three modules, each its own .wasm (and heap), each in a SIMD and a scalar
# build: the main one (`import 'quatkit'`), and those of the package's area
# entries `quatkit/rigid` and `quatkit/motion`, which the main download never
# fetches (each area's layer added ~16 KB gzipped when it was in the main
# module).  One source per area of the core; each holds the raw exports of
# that area (see src/scratch.hpp for the calling convention).  src/runtime.cpp
# (the output area, errors by name, enum values, heap statistics, build name)
# is in every module.  src/surface.cpp holds the main module's exports that
# take or return text (format, parse, Euler convention names) and the mean of
# an array; wasm/js/surface.js converts their strings.
set(quatkit_wasm_sources
  src/runtime.cpp src/scalar_functions_o3.cpp
  src/algebra.cpp src/rotation.cpp src/axis_angle.cpp src/matrices.cpp src/fast_path_fallbacks.cpp src/squad.cpp src/exp_log.cpp
  src/euler.cpp src/geometry.cpp src/sets.cpp src/random.cpp src/integration.cpp src/batch.cpp
  src/batch_slerp.cpp src/batch_kernels.cpp src/surface.cpp)
set(quatkit_rigid_wasm_sources src/runtime.cpp src/rigid.cpp src/rigid_kernels.cpp src/rigid_text.cpp)
set(quatkit_motion_wasm_sources src/runtime.cpp src/motion.cpp src/motion_sample.cpp)
# The hot paths: single operations a frame calls thousands of times, and the
# batch kernels.  -O3 there (at -Oz a multiply takes 29 ns instead of 6, a
# batch multiply 31 ns per element instead of 3); everything else is built
# for size (-Oz, below), which the download is judged by.  The exports behind the JS
# layer's fast paths (src/fast_path_fallbacks.cpp: multiply, rotate, slerp, nlerp …,
# whose common path runs in JS) are called only off it: built for size too.  Sampling tracks is
# a batch kernel too (the block slerp of keyframes_at, motion_sample.cpp).
# src/scalar_functions_o3.cpp: the -O3 copies of the scalar functions the
# batch kernels call (from_mat3, angular_distance, the Euler and
# rotation-vector conversions), listed second so the linker keeps them rather
# than the -Oz objects' copies (it keeps the first object's).
set(quatkit_wasm_hot_sources src/scalar_functions_o3.cpp src/algebra.cpp src/rotation.cpp src/axis_angle.cpp src/batch.cpp src/batch_slerp.cpp src/batch_kernels.cpp
  src/motion_sample.cpp)
set(quatkit_wasm_cold_sources ${quatkit_wasm_sources} src/rigid.cpp src/rigid_text.cpp src/motion.cpp)
list(REMOVE_ITEM quatkit_wasm_cold_sources ${quatkit_wasm_hot_sources})

# The JS layer (wasm/js/, one module per area of the API; see api.js) is
# bundled by bundle.mjs into ${QUATKIT_WASM_DIST}: index.js (the main entry,
# ready on import), create.js (`quatkit/create`), rigid.js and motion.js (the
# area entries `quatkit/rigid` and `quatkit/motion`, ready on import), their
# source maps, and index.cjs, rigid.cjs, motion.cjs (the CommonJS entries).
# Every module of wasm/js/ (a new one is picked up at the next build).
file(GLOB quatkit_wasm_js_paths CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/js/*.js" "${CMAKE_CURRENT_SOURCE_DIR}/js/*.cjs")
find_program(QUATKIT_NODE NAMES node nodejs REQUIRED)
file(MAKE_DIRECTORY "${QUATKIT_WASM_DIST}")
set(quatkit_wasm_js_outputs index.js index.js.map create.js create.js.map index.cjs
  rigid.js rigid.js.map rigid.cjs motion.js motion.js.map motion.cjs)
list(TRANSFORM quatkit_wasm_js_outputs PREPEND "${QUATKIT_WASM_DIST}/")
add_custom_command(
  OUTPUT ${quatkit_wasm_js_outputs}
  COMMAND "${QUATKIT_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/bundle.mjs" "${CMAKE_CURRENT_SOURCE_DIR}/js" "${QUATKIT_WASM_DIST}"
  DEPENDS ${quatkit_wasm_js_paths} bundle.mjs line_breaks.mjs
  COMMENT "Bundling wasm/js/ into the entries of ${QUATKIT_WASM_DIST}"
  VERBATIM)
add_custom_target(quatkit_wasm_js ALL DEPENDS ${quatkit_wasm_js_outputs})
# The declarations: quatkit.d.ts (the API, and the main entry), create.d.ts
# (`quatkit/create`), index.d.cts (`require('quatkit')`), and the area
# entries' rigid.d.ts / rigid.d.cts, motion.d.ts / motion.d.cts (their
# quaternion and vector types are quatkit.d.ts's).
foreach(declarations quatkit.d.ts create.d.ts index.d.cts rigid.d.ts rigid.d.cts motion.d.ts motion.d.cts)
  configure_file(${declarations} "${QUATKIT_WASM_DIST}/${declarations}" COPYONLY)
endforeach()

# libm's transcendental functions (sin, cos, atan2, exp, log and their float
# forms) are the JS engine's Math, imported directly (src/js_math.c, whose
# imports src/js_math.lib.js maps to the Math functions themselves): musl's
# code, tables and huge-angle reduction leave the .wasm, and a JS
# transcription of a core formula calling Math.* gets the wasm's bits.
enable_language(C)
list(APPEND quatkit_wasm_sources src/js_math.c)
# memcpy: an -Oz link takes libc's byte-by-byte loop; src/word_memcpy.c copies 8 bytes at a time
# (-fno-builtin: its loops must not become memcpy calls).
list(APPEND quatkit_wasm_sources src/word_memcpy.c)
set_source_files_properties(src/word_memcpy.c PROPERTIES COMPILE_OPTIONS "-O3;-fno-builtin;-fno-vectorize")
list(APPEND quatkit_rigid_wasm_sources src/js_math.c)
list(APPEND quatkit_motion_wasm_sources src/js_math.c)
set(quatkit_wasm_math_library "${CMAKE_CURRENT_SOURCE_DIR}/src/js_math.lib.js")

# Per source, after the build type's -O3.  (Not a target-wide -Oz: emcc keeps
# the size level of any -Oz it sees, so a later -O3 would not undo it.)
set_source_files_properties(${quatkit_wasm_hot_sources} PROPERTIES COMPILE_OPTIONS -O3)
# The batch kernels: vectorized as well without unrolling (same speed,
# measured), 1 KB gzipped smaller.  slerp_pairs's polynomial body (src/batch_slerp.cpp)
# too: its series and Newton steps are written out (detail/slerp_block.hpp),
# which the vectorizer needs; unrolling added 2 KB of .wasm for no gain.
set_source_files_properties(src/batch.cpp src/batch_slerp.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-unroll-loops")
# The kernels of batch_algebra.hpp and batch_conversions.hpp, one loop per kernel over float or
# double data (see src/batch_kernels.cpp): not vectorized (0.5 KB gzipped less).
set_source_files_properties(src/batch_kernels.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-unroll-loops;-fno-vectorize;-fno-slp-vectorize")
# Without unrolling or vectorization: 194 B gzipped less than plain -O3, the
# same speed but for fromMat3Array (31 -> 35-39 ns per element).
set_source_files_properties(src/scalar_functions_o3.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-unroll-loops;-fno-vectorize;-fno-slp-vectorize")
set_source_files_properties(${quatkit_wasm_cold_sources} PROPERTIES COMPILE_OPTIONS -Oz)

# The rigid-motion kernels: optimized for speed but not auto-vectorized — the
# simd build's vectorized loops cost 4 KB gzipped, for a gain the loads and
# stores of interleaved data mostly eat.  (At -Os they save 1 KB gzipped and
# skinning takes 2-3x as long.)  transform_points's float kernel is written
# with wasm SIMD instead (rigid_kernels.cpp: 2.3x faster, bit-identical).
set_source_files_properties(src/rigid_kernels.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-vectorize;-fno-slp-vectorize")

# One module `name` of `sources`: targets ${name}_simd and ${name}_scalar,
# written as ${name}_<flavour>.mjs / .wasm into ${QUATKIT_WASM_DIST}.
# `id`: what its qk_module_id() returns (src/runtime.cpp), by which the
# loader tells bytes of another module handed to it as `wasmBinary` (the
# export names are minified, so the glue of one module runs another's).
function(quatkit_wasm_module name id)
  foreach(flavour simd scalar)
    set(target ${name}_${flavour})
    add_executable(${target} ${ARGN})
    target_compile_definitions(${target} PRIVATE QUATKIT_WASM_MODULE_ID=${id})
    target_link_libraries(${target} PRIVATE quatkit::quatkit)
    target_compile_features(${target} PRIVATE cxx_std_17)
    # No fast-math at any optimization level: results are the native build's.
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror -ffp-contract=off -fno-exceptions)
    if(flavour STREQUAL "simd")
      target_compile_options(${target} PRIVATE -msimd128)
      target_link_options(${target} PRIVATE -msimd128)
    endif()
    # No embind: its JS runtime was 8 of the loader's 10 KB gzipped, for the
    # seven calls that src/surface.cpp now makes raw exports.
    target_link_options(${target} PRIVATE
      -Oz -fno-exceptions
      -sMALLOC=emmalloc            # smaller than dlmalloc; the heap sees few, large allocations
      -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createModule
      -sENVIRONMENT=web            # the loader hands the module its bytes: no Node-only code
      -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=2097152 -sTOTAL_STACK=65536
      -sFILESYSTEM=0 -sDYNAMIC_EXECUTION=0 -sINCOMING_MODULE_JS_API=instantiateWasm,wasmBinary
      -sEXPORTED_FUNCTIONS=_malloc,_free
      -sEXPORTED_RUNTIME_METHODS=HEAPF32,HEAPF64,HEAPU8
      "--js-library=${quatkit_wasm_math_library}")
    set_target_properties(${target} PROPERTIES
      SUFFIX ".mjs"
      RUNTIME_OUTPUT_DIRECTORY "${QUATKIT_WASM_DIST}")
    # Emscripten's loader minified further (see minify_glue.mjs), after each
    # link (and a relink when that script changes).
    set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/minify_glue.mjs" "${quatkit_wasm_math_library}")
    add_custom_command(TARGET ${target} POST_BUILD
      COMMAND "${QUATKIT_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/minify_glue.mjs" "${QUATKIT_WASM_DIST}/${target}.mjs"
      VERBATIM)
  endforeach()
endfunction()

# The ids are wasm/js/loader.js's mainFiles.moduleId and the area entries' (rigid_entry.js, motion_entry.js).
quatkit_wasm_module(quatkit 20261201 ${quatkit_wasm_sources})
quatkit_wasm_module(quatkit_rigid 20261202 ${quatkit_rigid_wasm_sources})
quatkit_wasm_module(quatkit_motion 20261203 ${quatkit_motion_wasm_sources})
