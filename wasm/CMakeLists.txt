# The WebAssembly module of the npm package, built with Emscripten
# (`emcmake cmake -S . -B build/wasm`).  Two builds of the same sources:
# quatkit_simd (-msimd128) and quatkit_scalar, chosen at load time by
# wasm/js/loader.js.  Everything lands in ${QUATKIT_WASM_DIST} — the package
# folder that package.json's "exports" and "files" point at — never in the
# source tree.
set(QUATKIT_WASM_DIST "${PROJECT_BINARY_DIR}/dist" CACHE PATH "Where the npm package's files are assembled")

set(quatkit_wasm_sources src/single_ops.cpp src/array_ops.cpp src/bindings.cpp)
set(quatkit_wasm_js index.js loader.js api.js errors.js validate.js heap_arrays.js)

# The JS layer and the declarations are copied next to the modules (tracked
# by CMake, so an edit in wasm/js/ is picked up by the next build).
foreach(file IN LISTS quatkit_wasm_js)
  configure_file(js/${file} "${QUATKIT_WASM_DIST}/${file}" COPYONLY)
endforeach()
configure_file(quatkit.d.ts "${QUATKIT_WASM_DIST}/quatkit.d.ts" COPYONLY)

foreach(flavour simd scalar)
  set(target quatkit_${flavour})
  add_executable(${target} ${quatkit_wasm_sources})
  target_link_libraries(${target} PRIVATE quatkit::quatkit)
  target_compile_features(${target} PRIVATE cxx_std_17)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror -ffp-contract=off -fno-exceptions)
  if(flavour STREQUAL "simd")
    target_compile_options(${target} PRIVATE -msimd128)
    target_link_options(${target} PRIVATE -msimd128)
  endif()
  target_link_options(${target} PRIVATE
    --bind
    -fno-exceptions
    -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createModule
    -sENVIRONMENT=web            # the loader hands the module its bytes: no Node-only code
    -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=2097152 -sTOTAL_STACK=65536
    -sFILESYSTEM=0 -sDYNAMIC_EXECUTION=0 -sINCOMING_MODULE_JS_API=instantiateWasm,wasmBinary
    -sEXPORTED_FUNCTIONS=_malloc,_free
    -sEXPORTED_RUNTIME_METHODS=HEAPF32,HEAPF64,HEAPU8,UTF8ToString)
  set_target_properties(${target} PROPERTIES
    SUFFIX ".mjs"
    RUNTIME_OUTPUT_DIRECTORY "${QUATKIT_WASM_DIST}")
endforeach()
