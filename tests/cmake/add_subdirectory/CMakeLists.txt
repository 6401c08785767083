# A user's project that vendors the quatkit source tree.
cmake_minimum_required(VERSION 3.16)
project(quatkit_add_subdirectory_consumer LANGUAGES CXX)
add_subdirectory("${QUATKIT_SOURCE_DIR}" quatkit)
if(TARGET test_algebra OR QUATKIT_BUILD_TESTS)
  message(FATAL_ERROR "quatkit built its own tests inside a parent project")
endif()
add_executable(consumer ../find_package/consumer.cpp)
target_link_libraries(consumer PRIVATE quatkit::quatkit)
