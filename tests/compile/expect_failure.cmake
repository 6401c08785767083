# Compiles SOURCE and passes only if the compiler refuses it with an error
# matching EXPECT (a compile-time check that cannot be a static_assert).
#   -DCXX=<compiler> -DINCLUDE=<core/include> -DSOURCE=<file> -DEXPECT=<regex>
execute_process(COMMAND "${CXX}" -std=c++17 -fsyntax-only "-I${INCLUDE}" "${SOURCE}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "${SOURCE} compiled, but must not")
endif()
if(NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "${SOURCE} failed, but without `${EXPECT}`:\n${err}")
endif()
message(STATUS "${SOURCE} is refused as expected (${EXPECT})")
