# The library: an INTERFACE target over the headers in include/quatkit/.
include(GNUInstallDirs)
add_library(quatkit INTERFACE)
add_library(quatkit::quatkit ALIAS quatkit)
target_include_directories(quatkit INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(quatkit INTERFACE cxx_std_17)

if(QUATKIT_INSTALL)
  include(CMakePackageConfigHelpers)
  set(quatkit_config_dir "${CMAKE_INSTALL_DATADIR}/cmake/quatkit")

  install(DIRECTORY include/quatkit DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  install(TARGETS quatkit EXPORT quatkitTargets)
  install(EXPORT quatkitTargets NAMESPACE quatkit:: DESTINATION "${quatkit_config_dir}")

  configure_package_config_file(quatkitConfig.cmake.in
    "${PROJECT_BINARY_DIR}/quatkitConfig.cmake"
    INSTALL_DESTINATION "${quatkit_config_dir}")
  # Header-only: the package fits any architecture (no sizeof(void*) check).
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/quatkitConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES "${PROJECT_BINARY_DIR}/quatkitConfig.cmake" "${PROJECT_BINARY_DIR}/quatkitConfigVersion.cmake"
    DESTINATION "${quatkit_config_dir}")

  configure_file(quatkit.pc.in "${PROJECT_BINARY_DIR}/quatkit.pc" @ONLY)
  install(FILES "${PROJECT_BINARY_DIR}/quatkit.pc" DESTINATION "${CMAKE_INSTALL_DATADIR}/pkgconfig")
endif()
