# Compile checks: every public header compiles on its own (it includes what
# it uses) as C++17 and as C++20, with the project's warnings as errors.
set(quatkit_public_headers
  result vec3 quaternion algebra matrix to_matrix rotate axis_angle
  from_matrix mean align rotation_vector exp_log slerp squad integrate euler
  angular_distance from_two_vectors look_rotation swing_twist random text batch batch_algebra batch_conversions
  pose dual_quaternion screw trs skinning rigid_batch
  keyframe_track gltf_sampler rotation_spline rotate_towards squad_track trajectory
  quatkit)

set(sources "")
foreach(header IN LISTS quatkit_public_headers)
  set(source "${CMAKE_CURRENT_BINARY_DIR}/include_${header}.cpp")
  file(CONFIGURE OUTPUT "${source}" CONTENT "#include <quatkit/${header}.hpp>\n#include <quatkit/${header}.hpp>  // include guard works\n")
  list(APPEND sources "${source}")
endforeach()
list(APPEND sources "${CMAKE_CURRENT_SOURCE_DIR}/instantiate_all.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/natural_calls.cpp")  # the calls users write first deduce, and keep the precision

foreach(standard 17 20)
  add_library(quatkit_compile_check_cxx${standard} OBJECT ${sources})
  target_link_libraries(quatkit_compile_check_cxx${standard} PRIVATE quatkit::quatkit quatkit_warnings)
  set_target_properties(quatkit_compile_check_cxx${standard} PROPERTIES
    CXX_STANDARD ${standard} CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # The headers are clean under clang's -Wsign-conversion (the test suites
    # are not, so it is not in quatkit_warnings); GCC's also flags
    # `int` array bounds, which are fine.
    target_compile_options(quatkit_compile_check_cxx${standard} PRIVATE -Wsign-conversion)
  endif()
endforeach()

# The adapters (quatkit/interop/) compile alone too, where their library is installed.
find_package(Eigen3 3.3 QUIET NO_MODULE)
find_package(glm QUIET)
foreach(adapter eigen glm)
  set(library Eigen3::Eigen)
  if(adapter STREQUAL "glm")
    set(library glm::glm)
  endif()
  if(TARGET ${library})
    set(source "${CMAKE_CURRENT_BINARY_DIR}/include_interop_${adapter}.cpp")
    file(CONFIGURE OUTPUT "${source}" CONTENT "#include <quatkit/interop/${adapter}.hpp>\n#include <quatkit/interop/${adapter}.hpp>\n")
    add_library(quatkit_compile_check_${adapter} OBJECT "${source}")
    target_link_libraries(quatkit_compile_check_${adapter} PRIVATE quatkit::quatkit quatkit_warnings ${library})
    if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      target_compile_options(quatkit_compile_check_${adapter} PRIVATE -Wsign-conversion)
    endif()
  endif()
endforeach()

# The README's adapter example, extracted so it cannot drift from what compiles.
include(${PROJECT_SOURCE_DIR}/tests/cmake/readme_example.cmake)
quatkit_readme_example(interop.cpp "${CMAKE_CURRENT_BINARY_DIR}/readme_interop.cpp")
if(TARGET Eigen3::Eigen AND TARGET glm::glm)
  add_library(quatkit_compile_check_readme_interop OBJECT "${CMAKE_CURRENT_BINARY_DIR}/readme_interop.cpp")
  target_link_libraries(quatkit_compile_check_readme_interop PRIVATE quatkit::quatkit quatkit_warnings Eigen3::Eigen glm::glm)
endif()

# Checks whose outcome is a refused compilation, so not a static_assert:
#   compile.fast_math                 every header stops -ffast-math / -ffinite-math-only /
#                                     -Ofast unless QUATKIT_ALLOW_FAST_MATH is defined
#   compile.euler_parse_rejects_invalid a malformed string in a constexpr euler_convention::parse
set(include_dir "${PROJECT_SOURCE_DIR}/core/include")
add_test(NAME compile.fast_math COMMAND ${CMAKE_COMMAND}
  -DCXX=${CMAKE_CXX_COMPILER} -DINCLUDE=${include_dir} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fast_math
  -DINSTANTIATE=${CMAKE_CURRENT_SOURCE_DIR}/instantiate_all.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/fast_math.cmake)
add_test(NAME compile.euler_parse_rejects_invalid COMMAND ${CMAKE_COMMAND}
  -DCXX=${CMAKE_CXX_COMPILER} -DINCLUDE=${include_dir} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/invalid_euler_string.cpp
  -DEXPECT=euler_convention_string_is_invalid -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
