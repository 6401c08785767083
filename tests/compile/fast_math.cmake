# -ffast-math makes NaN and infinity undetectable, so every quatkit header
# must stop the build under it (and under -ffinite-math-only alone), naming
# the opt-in; with -DQUATKIT_ALLOW_FAST_MATH the whole API compiles.
#   -DCXX=<compiler> -DINCLUDE=<core/include> -DWORK=<scratch dir> -DINSTANTIATE=<instantiate_all.cpp>
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(GLOB headers RELATIVE "${INCLUDE}" "${INCLUDE}/quatkit/*.hpp")
list(LENGTH headers count)
if(count LESS 20)
  message(FATAL_ERROR "found only ${count} headers in ${INCLUDE}/quatkit")
endif()

function(compile outcome source)
  set(stop "")
  if(outcome STREQUAL "fails")
    set(stop -Wfatal-errors)  # stop at the #error instead of parsing the rest
  endif()
  execute_process(COMMAND "${CXX}" -std=c++17 -fsyntax-only ${stop} "-I${INCLUDE}" ${ARGN} "${source}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(outcome STREQUAL "fails")
    if(rc EQUAL 0)
      message(FATAL_ERROR "${source} compiled with ${ARGN}, but quatkit must refuse it")
    elseif(NOT err MATCHES "QUATKIT_ALLOW_FAST_MATH")
      message(FATAL_ERROR "${source} failed with ${ARGN}, but not with quatkit's message:\n${err}")
    endif()
  elseif(NOT rc EQUAL 0)
    message(FATAL_ERROR "${source} does not compile with ${ARGN}:\n${err}")
  endif()
endfunction()

foreach(header IN LISTS headers)
  string(MAKE_C_IDENTIFIER "${header}" name)
  set(source "${WORK}/${name}.cpp")
  file(WRITE "${source}" "#include <${header}>\n")
  compile(fails "${source}" -ffast-math)
endforeach()
compile(fails "${WORK}/quatkit_quatkit_hpp.cpp" -ffinite-math-only)
compile(fails "${WORK}/quatkit_quatkit_hpp.cpp" -Ofast)
compile(builds "${WORK}/quatkit_quatkit_hpp.cpp" -fno-fast-math)
compile(builds "${INSTANTIATE}" -ffast-math -DQUATKIT_ALLOW_FAST_MATH)
message(STATUS "all ${count} headers refuse -ffast-math without QUATKIT_ALLOW_FAST_MATH, and build with it")
