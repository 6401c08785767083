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

  # pkg-config: relocatable (the prefix is found from the .pc file's own
  # directory) and with normalized paths (no "//" or "/./", whatever the
  # spelling of CMAKE_INSTALL_INCLUDEDIR / CMAKE_INSTALL_DATADIR).  Absolute
  # install directories cannot be relocated and are written as they are.
  set(quatkit_pc_dir "${CMAKE_INSTALL_DATADIR}/pkgconfig")
  if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}" OR IS_ABSOLUTE "${quatkit_pc_dir}")
    get_filename_component(quatkit_pc_prefix "${CMAKE_INSTALL_PREFIX}" ABSOLUTE)
    get_filename_component(quatkit_pc_includedir "${CMAKE_INSTALL_INCLUDEDIR}" ABSOLUTE BASE_DIR "${quatkit_pc_prefix}")
    file(RELATIVE_PATH include_rel "${quatkit_pc_prefix}" "${quatkit_pc_includedir}")
    if(NOT include_rel MATCHES "^\\.\\.")  # under the prefix: say so
      set(quatkit_pc_includedir "\${prefix}/${include_rel}")
    endif()
  else()
    set(root "/quatkit-install-prefix")  # a stand-in prefix: only the relative paths matter
    get_filename_component(pc_dir "${quatkit_pc_dir}" ABSOLUTE BASE_DIR "${root}")
    get_filename_component(include_dir "${CMAKE_INSTALL_INCLUDEDIR}" ABSOLUTE BASE_DIR "${root}")
    file(RELATIVE_PATH up "${pc_dir}" "${root}")
    file(RELATIVE_PATH include_rel "${root}" "${include_dir}")
    string(REGEX REPLACE "/+$" "" up "${up}")  # RELATIVE_PATH may end in a slash
    set(quatkit_pc_prefix "\${pcfiledir}/${up}")
    set(quatkit_pc_includedir "\${prefix}/${include_rel}")
  endif()
  configure_file(quatkit.pc.in "${PROJECT_BINARY_DIR}/quatkit.pc" @ONLY)
  install(FILES "${PROJECT_BINARY_DIR}/quatkit.pc" DESTINATION "${quatkit_pc_dir}")

  # The licence travels with the headers (MIT asks for it in every copy).
  install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/quatkit")
endif()
