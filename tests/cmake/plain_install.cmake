# What a C++ user runs: `cmake -S . -B build && cmake --install build`, here
# with Catch2 hidden (no optional dependency present).  The configure must
# succeed, the build must compile nothing (header-only), and the install
# must carry the headers, the CMake package, a normalized relocatable .pc
# file and the LICENSE.  Then the same with tests requested and Catch2
# hidden: the configure still succeeds and says why the suites are skipped.
#   -DSOURCE=<quatkit source> -DWORK=<scratch dir> -DGENERATOR=... -DCXX=...
file(REMOVE_RECURSE "${WORK}")
set(build "${WORK}/build")
set(prefix "${WORK}/prefix")
set(common -G "${GENERATOR}" -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_DISABLE_FIND_PACKAGE_Catch2=ON)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}${err}" PARENT_SCOPE)
endfunction()

# 1. The plain configure, build and install.
run("the plain configure" "${CMAKE_COMMAND}" -S "${SOURCE}" -B "${build}" ${common})
file(STRINGS "${build}/CMakeCache.txt" tests_option REGEX "^QUATKIT_BUILD_TESTS:")
if(NOT tests_option STREQUAL "QUATKIT_BUILD_TESTS:BOOL=OFF")
  message(FATAL_ERROR "a plain configure should not build the tests: ${tests_option}")
endif()
run("the build" "${CMAKE_COMMAND}" --build "${build}")
file(GLOB_RECURSE objects "${build}/*.o" "${build}/*.obj" "${build}/*.a")
list(FILTER objects EXCLUDE REGEX "/CMakeFiles/[0-9.]+/")  # CMake's own compiler checks
if(objects)
  message(FATAL_ERROR "a plain build of a header-only library compiled something:\n${objects}")
endif()
run("the target list" "${CMAKE_COMMAND}" --build "${build}" --target help)
if(out MATCHES "test_|compile_check|native_reference")
  message(FATAL_ERROR "a plain configure defines test targets:\n${out}")
endif()
run("the install" "${CMAKE_COMMAND}" --install "${build}" --prefix "${prefix}")

# 2. The LICENSE, byte for byte.
file(READ "${SOURCE}/LICENSE" license_source)
if(NOT EXISTS "${prefix}/share/doc/quatkit/LICENSE")
  message(FATAL_ERROR "the install has no share/doc/quatkit/LICENSE")
endif()
file(READ "${prefix}/share/doc/quatkit/LICENSE" license_installed)
if(NOT license_installed STREQUAL license_source)
  message(FATAL_ERROR "the installed LICENSE differs from the source's")
endif()

# 3. The .pc file: the prefix found from the file's own directory, the include
# directory spelled through ${prefix}, and a -I flag with no "//" or "/./".
file(READ "${prefix}/share/pkgconfig/quatkit.pc" pc)
foreach(line "prefix=\${pcfiledir}/../.." "includedir=\${prefix}/include" "Cflags: -I\${includedir}")
  string(FIND "${pc}" "${line}\n" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "quatkit.pc lacks the line `${line}`:\n${pc}")
  endif()
endforeach()
set(ENV{PKG_CONFIG_PATH} "${prefix}/share/pkgconfig")
run("pkg-config --cflags" pkg-config --cflags quatkit)
string(STRIP "${out}" cflags)
if(cflags MATCHES "//|/\\./" OR NOT cflags MATCHES "^-I(.*)$")
  message(FATAL_ERROR "pkg-config --cflags quatkit gives `${cflags}`")
endif()
get_filename_component(resolved "${CMAKE_MATCH_1}" REALPATH)
get_filename_component(expected "${prefix}/include" REALPATH)
if(NOT resolved STREQUAL expected)
  message(FATAL_ERROR "pkg-config points at ${resolved}, not ${expected}")
endif()

# 4. An unusual spelling of the include directory still gives a clean .pc.
run("a configure with INCLUDEDIR ./include/" "${CMAKE_COMMAND}" -S "${SOURCE}" -B "${WORK}/build-spelling" ${common}
    "-DCMAKE_INSTALL_INCLUDEDIR=./include/")
file(READ "${WORK}/build-spelling/quatkit.pc" pc)
if(NOT pc MATCHES "\nincludedir=\\\${prefix}/include\n")
  message(FATAL_ERROR "INCLUDEDIR ./include/ gave:\n${pc}")
endif()

# 5. Tests requested, Catch2 absent: configures, and says so.
run("a configure with tests and no Catch2" "${CMAKE_COMMAND}" -S "${SOURCE}" -B "${WORK}/build-tests" ${common}
    -DQUATKIT_BUILD_TESTS=ON)
string(REGEX REPLACE "[ \t\r\n]+" " " out "${out}")  # CMake wraps warnings
if(NOT out MATCHES "Catch2 was not found: the Catch2 suites \\(tests/core\\) are skipped")
  message(FATAL_ERROR "no message about the skipped Catch2 suites:\n${out}")
endif()
message(STATUS "plain configure + install: nothing compiled; LICENSE, CMake package and ${cflags} installed")
