# Native test suites: Catch2 (core/), header compile checks (compile/),
# consumer projects built against the library as a user would (cmake/), and
# the native side of the native <-> wasm agreement test (wasm/).

# Warnings are errors in our own targets only; consumers never inherit them.
add_library(quatkit_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # -ffp-contract=off: no fused multiply-add contraction, so native and wasm
  # results agree.  GCC's vectorizer may still emit fused multiply-adds (e.g.
  # vfmaddsub) when FMA is enabled by -march (e.g. -march=native), so exact
  # native <-> wasm agreement is only claimed for the default x86-64 target.
  target_compile_options(quatkit_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Werror
    -ffp-contract=off)
endif()
if(QUATKIT_SANITIZE)
  target_compile_options(quatkit_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(quatkit_warnings INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(core)
add_subdirectory(compile)
add_subdirectory(wasm)  # the native reference program the wasm agreement test runs
if(NOT QUATKIT_SANITIZE)
  add_subdirectory(cmake)
endif()
