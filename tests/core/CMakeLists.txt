# The Catch2 suite for core/: one executable per area, each a CTest test.
# Accepts Catch2 2.x (Debian 12) and 3.x (newer systems).
find_package(Catch2 REQUIRED)

add_library(quatkit_catch_main OBJECT catch_main.cpp)
target_link_libraries(quatkit_catch_main PUBLIC quatkit::quatkit quatkit_warnings)
if(Catch2_VERSION VERSION_GREATER_EQUAL 3)
  target_link_libraries(quatkit_catch_main PUBLIC Catch2::Catch2WithMain)
  target_compile_definitions(quatkit_catch_main PUBLIC QUATKIT_CATCH3)
else()
  target_link_libraries(quatkit_catch_main PUBLIC Catch2::Catch2)
endif()

set(quatkit_core_test_areas
  algebra            # sheet §3–4: arithmetic, norm, inverse, equality, canonical form
  axis_angle_rotate  # sheet §5: axis–angle, v' = q v q⁻¹, composition
  matrix             # sheet §6 and note 8: M_q, 4×4, orthogonality error
  sheet_identities   # the sheet's identities as properties over random inputs
  from_matrix        # matrix → quaternion (Shepperd/Markley, orthogonalizing)
  mean_align         # Markley mean, Wahba alignment
  rotation_vector
  exp_log
  slerp              # sheet §7 done right: slerp, nlerp, squad
  integrate
  euler              # 12 sequences × intrinsic/extrinsic
  geometry           # angular distance, two vectors, look rotation, swing–twist
  random
  text
  batch
  magnitudes         # "any non-zero q" over the whole finite range; the raw arithmetic's domain
)
foreach(area IN LISTS quatkit_core_test_areas)
  add_executable(test_${area} test_${area}.cpp)
  target_link_libraries(test_${area} PRIVATE quatkit_catch_main)
  add_test(NAME core.${area} COMMAND test_${area})
endforeach()
