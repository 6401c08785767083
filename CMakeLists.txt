# quatkit — one quaternion library: core/ (header-only C++17, the math),
# wasm/ (Emscripten bindings + npm package), web/ (playground), tests/.
cmake_minimum_required(VERSION 3.16)
project(quatkit VERSION 0.1.0 DESCRIPTION "Quaternions and 3-D rotations, exact at the edges" LANGUAGES CXX)

# Options default on only when quatkit is the top-level project, so a parent
# that uses add_subdirectory gets the library target and nothing else.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(QUATKIT_IS_TOP_LEVEL ON)
else()
  set(QUATKIT_IS_TOP_LEVEL OFF)
endif()
include(CMakeDependentOption)
# Tests are off by default even at the top level: `cmake -S . -B build &&
# cmake --install build` installs a header-only library and compiles nothing.
# `npm test` (scripts/native.mjs) turns them on.
cmake_dependent_option(QUATKIT_BUILD_TESTS "Build the Catch2 suite (skipped with a message if Catch2 2.13+ is missing), compile checks and CMake consumer tests" OFF "QUATKIT_IS_TOP_LEVEL;NOT EMSCRIPTEN" OFF)
option(QUATKIT_INSTALL "Generate the install rules (headers, CMake package, pkg-config)" ${QUATKIT_IS_TOP_LEVEL})
cmake_dependent_option(QUATKIT_BUILD_WASM "Build the WebAssembly module (wasm/)" ON "EMSCRIPTEN" OFF)
option(QUATKIT_SANITIZE "Build the tests with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(QUATKIT_FUZZ "Build the libFuzzer targets in tests/fuzz (clang++ only; run them with scripts/fuzz.mjs)" OFF)
option(QUATKIT_BENCHMARKS "Build the native benchmarks (bench/; needs Google Benchmark, Eigen 3.4, GLM)" OFF)

add_subdirectory(core)

if(QUATKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(QUATKIT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(QUATKIT_BENCHMARKS AND NOT EMSCRIPTEN)
  add_subdirectory(bench)
endif()

if(QUATKIT_BUILD_WASM AND EXISTS "${PROJECT_SOURCE_DIR}/wasm/CMakeLists.txt")
  add_subdirectory(wasm)
endif()
