# native_reference: the core compiled natively (same -ffp-contract=off as the
# wasm build), driven by tests/wasm/native_agreement.test.js, which expects it
# at build/native/tests/wasm/native_reference.  Not a CTest test itself.
if(NOT QUATKIT_SANITIZE)
  add_executable(native_reference native_reference.cpp)
  target_link_libraries(native_reference PRIVATE quatkit::quatkit quatkit_warnings)
  target_compile_features(native_reference PRIVATE cxx_std_17)
endif()
