# Compile checks: every public header compiles on its own (it includes what
# it uses) as C++17 and as C++20, with the project's warnings as errors.
set(quatkit_public_headers
  result vec3 quaternion algebra matrix to_matrix rotate axis_angle
  from_matrix mean align rotation_vector exp_log slerp squad integrate euler
  angular_distance from_two_vectors look_rotation swing_twist random text batch
  quatkit)

set(sources "")
foreach(header IN LISTS quatkit_public_headers)
  set(source "${CMAKE_CURRENT_BINARY_DIR}/include_${header}.cpp")
  file(CONFIGURE OUTPUT "${source}" CONTENT "#include <quatkit/${header}.hpp>\n#include <quatkit/${header}.hpp>  // include guard works\n")
  list(APPEND sources "${source}")
endforeach()
list(APPEND sources "${CMAKE_CURRENT_SOURCE_DIR}/instantiate_all.cpp")

foreach(standard 17 20)
  add_library(quatkit_compile_check_cxx${standard} OBJECT ${sources})
  target_link_libraries(quatkit_compile_check_cxx${standard} PRIVATE quatkit::quatkit quatkit_warnings)
  set_target_properties(quatkit_compile_check_cxx${standard} PROPERTIES
    CXX_STANDARD ${standard} CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
endforeach()
