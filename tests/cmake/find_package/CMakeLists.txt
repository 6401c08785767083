# A user's project that finds an installed quatkit.
cmake_minimum_required(VERSION 3.16)
project(quatkit_find_package_consumer LANGUAGES CXX)
find_package(quatkit 0.1 CONFIG REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE quatkit::quatkit)
add_executable(readme_example "${README_EXAMPLE}")
target_link_libraries(readme_example PRIVATE quatkit::quatkit)
