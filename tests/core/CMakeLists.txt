# The Catch2 suite for core/: one executable per area, each a CTest test.
# Accepts Catch2 2.13 (Debian 12) and 3.x (newer systems).  Without Catch2
# the rest of the build still configures (a plain configure must never need
# an optional dependency), and one failing test says why the suites are
# missing, so that `ctest` cannot pass with the core suites silently absent.
find_package(Catch2 QUIET)
if(NOT Catch2_FOUND OR Catch2_VERSION VERSION_LESS 2.13)
  set(why "Catch2 2.13 or 3.x was not found (found: ${Catch2_VERSION})")
  if(NOT Catch2_FOUND)
    set(why "Catch2 was not found")
  endif()
  message(WARNING "quatkit: ${why}: the Catch2 suites (tests/core) are skipped. "
    "Install Catch2 (Debian: apt-get install catch2) or set Catch2_DIR, or configure with -DQUATKIT_BUILD_TESTS=OFF.")
  add_test(NAME core.catch2_missing COMMAND ${CMAKE_COMMAND} -E echo "${why}: the core suites were not built")
  set_tests_properties(core.catch2_missing PROPERTIES FAIL_REGULAR_EXPRESSION "not built")
  return()
endif()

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
  batch_kernels      # batch_algebra.hpp, batch_conversions.hpp: each element = the scalar function
  call_forms         # string conventions, braced lists and mixed scalar types = the typed forms
  magnitudes         # "any non-zero q" over the whole finite range; the raw arithmetic's domain
  pose               # rigid motion: x ↦ R x + t, composition, inverse, text
  dual_quaternion    # σ = q + ε ½ t q: algebra, norm, exp/log, flat orders
  screw              # screw parameters, exp coordinates, ScLERP (mpmath fixture)
  trs                # pose ↔ 4×4, TRS compose/decompose
  skinning           # dual-quaternion and linear blend skinning
  rigid_batch        # kernels over arrays of poses and points
  keyframe_track     # time-keyed slerp tracks (scipy Slerp reference), resampling
  gltf_sampler       # glTF 2.0 STEP / LINEAR / CUBICSPLINE rotation samplers
  rotation_spline    # C² spline (scipy RotationSpline reference), squad with times
  rotate_towards
  trajectory         # angular velocity along samples, Magnus integration of ω(t)
)
foreach(area IN LISTS quatkit_core_test_areas)
  add_executable(test_${area} test_${area}.cpp)
  target_link_libraries(test_${area} PRIVATE quatkit_catch_main)
  add_test(NAME core.${area} COMMAND test_${area})
endforeach()

# The batch kernels' wide paths (AVX and AVX-512 registers where this machine
# has them; the suites above are built for x86-64's baseline, SSE2): the batch
# suite built for this machine, with FMA off.  Where the machine has AVX-512,
# -mno-fma does not turn fused multiply-adds off (AVX-512F has its own, and
# defines __FP_FAST_FMA), and GCC 12's vectorizer forms vfmaddsub in the
# quaternion product even under -ffp-contract=off; test_batch.cpp then holds
# the kernels to 8 ulp of the scalar functions instead of the same bits.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_executable(test_batch_native test_batch.cpp)
  target_link_libraries(test_batch_native PRIVATE quatkit_catch_main)
  target_compile_options(test_batch_native PRIVATE -march=native -mno-fma)
  add_test(NAME core.batch_native COMMAND test_batch_native)
endif()

# The Eigen and GLM adapters (quatkit/interop/), against the real libraries
# (Debian: libeigen3-dev, libglm-dev; `npm test` installs them).  Missing, they
# are skipped like Catch2 above: with a warning and a failing test.
find_package(Eigen3 3.3 QUIET NO_MODULE)
find_package(glm QUIET)
function(quatkit_interop_missing name why)
  message(WARNING "quatkit: ${why}: ${name} is not tested")
  add_test(NAME core.${name}_missing COMMAND ${CMAKE_COMMAND} -E echo "${why}: ${name} was not built")
  set_tests_properties(core.${name}_missing PROPERTIES FAIL_REGULAR_EXPRESSION "not built")
endfunction()
if(TARGET Eigen3::Eigen)
  add_executable(test_interop_eigen test_interop_eigen.cpp)
  target_link_libraries(test_interop_eigen PRIVATE quatkit_catch_main Eigen3::Eigen)
  add_test(NAME core.interop_eigen COMMAND test_interop_eigen)
else()
  quatkit_interop_missing(interop_eigen "Eigen 3.3+ was not found")
endif()
if(TARGET glm::glm)
  # Twice: GLM's default storage (x, y, z, w) and GLM_FORCE_QUAT_DATA_WXYZ.
  foreach(variant glm glm_wxyz)
    add_executable(test_interop_${variant} test_interop_glm.cpp)
    target_link_libraries(test_interop_${variant} PRIVATE quatkit_catch_main glm::glm)
    add_test(NAME core.interop_${variant} COMMAND test_interop_${variant})
  endforeach()
  target_compile_definitions(test_interop_glm_wxyz PRIVATE GLM_FORCE_QUAT_DATA_WXYZ)
else()
  quatkit_interop_missing(interop_glm "GLM was not found")
endif()

# The rigid-motion reference computed by mpmath (tests/core/reference/make_rigid_reference.py).
target_compile_definitions(test_screw PRIVATE QUATKIT_RIGID_REFERENCE="${CMAKE_CURRENT_SOURCE_DIR}/reference/rigid_reference.txt")
# The scipy reference read by the motion suites (tests/core/reference/make_motion_reference.py).
foreach(area IN ITEMS keyframe_track rotation_spline)
  target_compile_definitions(test_${area} PRIVATE
    QUATKIT_MOTION_REFERENCE="${CMAKE_CURRENT_SOURCE_DIR}/reference/motion_scipy.txt")
endforeach()
