# Consumer projects, built the way a C++ user would build against quatkit:
#   cmake.install          installs this build into a staging prefix
#   cmake.find_package     find_package(quatkit 0.1 CONFIG) from a *moved* copy of
#                          that prefix (relocatable), builds the README example too
#   cmake.version_mismatch find_package(quatkit 0.2) must refuse 0.1.x
#   cmake.pkg_config       compiles against quatkit.pc from the moved prefix
#   cmake.add_subdirectory the source tree vendored with add_subdirectory
#   cmake.plain_install    the README's plain `cmake -S . -B build && cmake --install build`
#                          with Catch2 hidden: compiles nothing, installs LICENSE and a clean .pc
#   cmake.options_documented every CMake option is in the README

# The README's C++ example, extracted so the README cannot drift from what compiles.
include(readme_example.cmake)
quatkit_readme_example(readme.cpp "${CMAKE_CURRENT_BINARY_DIR}/readme.cpp")
file(READ "${PROJECT_SOURCE_DIR}/README.md" readme_text)
string(REGEX MATCH "<!-- expected output -->[ \t\r\n]*```text\n([^`]*)\n```" _ "${readme_text}")
set(readme_expected "${CMAKE_MATCH_1}")
string(REGEX REPLACE "([][().*+?^$|\\\\])" "\\\\\\1" readme_expected_regex "${readme_expected}")

set(staging "${CMAKE_CURRENT_BINARY_DIR}/prefix-staging")
set(moved "${CMAKE_CURRENT_BINARY_DIR}/prefix-moved")
set(build_options -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})

add_test(NAME cmake.install COMMAND ${CMAKE_COMMAND}
  -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSTAGING=${staging} -DMOVED=${moved}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_move.cmake)
set_tests_properties(cmake.install PROPERTIES FIXTURES_SETUP quatkit_installed)

add_test(NAME cmake.find_package COMMAND ${CMAKE_CTEST_COMMAND}
  --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/find_package ${CMAKE_CURRENT_BINARY_DIR}/find_package
  --build-generator ${CMAKE_GENERATOR}
  --build-options ${build_options} -DCMAKE_PREFIX_PATH=${moved} -DREADME_EXAMPLE=${CMAKE_CURRENT_BINARY_DIR}/readme.cpp
  --test-command readme_example)
set_tests_properties(cmake.find_package PROPERTIES FIXTURES_REQUIRED quatkit_installed
  PASS_REGULAR_EXPRESSION "${readme_expected_regex}")

add_test(NAME cmake.version_mismatch COMMAND ${CMAKE_CTEST_COMMAND}
  --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/version_mismatch ${CMAKE_CURRENT_BINARY_DIR}/version_mismatch
  --build-generator ${CMAKE_GENERATOR} --build-options -DCMAKE_PREFIX_PATH=${moved})
set_tests_properties(cmake.version_mismatch PROPERTIES FIXTURES_REQUIRED quatkit_installed
  PASS_REGULAR_EXPRESSION "considered but not accepted")

add_test(NAME cmake.pkg_config COMMAND ${CMAKE_COMMAND}
  -DPREFIX=${moved} -DCXX=${CMAKE_CXX_COMPILER} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/find_package/consumer.cpp
  -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/pkg_config_consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/pkg_config_build.cmake)
set_tests_properties(cmake.pkg_config PROPERTIES FIXTURES_REQUIRED quatkit_installed)

add_test(NAME cmake.add_subdirectory COMMAND ${CMAKE_CTEST_COMMAND}
  --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/add_subdirectory ${CMAKE_CURRENT_BINARY_DIR}/add_subdirectory
  --build-generator ${CMAKE_GENERATOR}
  --build-options ${build_options} -DQUATKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  --test-command consumer)

add_test(NAME cmake.plain_install COMMAND ${CMAKE_COMMAND}
  -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/plain_install
  -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/plain_install.cmake)

add_test(NAME cmake.options_documented COMMAND ${CMAKE_COMMAND}
  -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/options_documented.cmake)
