# Installs the build into a fresh staging prefix, then moves it, so the
# consumers prove the installed package has no absolute paths baked in.
file(REMOVE_RECURSE "${STAGING}" "${MOVED}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${STAGING}" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
foreach(required include/quatkit/quatkit.hpp share/cmake/quatkit/quatkitConfig.cmake
                 share/cmake/quatkit/quatkitConfigVersion.cmake share/cmake/quatkit/quatkitTargets.cmake
                 share/pkgconfig/quatkit.pc share/doc/quatkit/LICENSE
                 include/quatkit/interop/eigen.hpp include/quatkit/interop/glm.hpp)
  if(NOT EXISTS "${STAGING}/${required}")
    message(FATAL_ERROR "install is missing ${required}")
  endif()
endforeach()
file(RENAME "${STAGING}" "${MOVED}")
