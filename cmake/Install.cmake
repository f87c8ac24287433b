# cmake --install: the public headers, the two libraries (liblanevm.so, the
# full one, and liblanevm_core.so, the core without the compiler), the
# lanevm command, a CMake package (find_package(lanevm) gives lanevm::lanevm
# and lanevm::core, components of the same name) and a pkg-config file for
# each library (lanevm.pc, lanevm-core.pc).
include(CMakePackageConfigHelpers)

install(TARGETS lanevm_library lanevm_core_library EXPORT lanevmTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/include/lanevm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS lanevm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/lanevm)
install(EXPORT lanevmTargets NAMESPACE lanevm:: DESTINATION ${package_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/lanevmConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/lanevmConfig.cmake INSTALL_DESTINATION ${package_dir})
# Before 1.0 a minor version may change the ABI.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/lanevmConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/lanevmConfig.cmake ${PROJECT_BINARY_DIR}/lanevmConfigVersion.cmake
        DESTINATION ${package_dir})

# The .pc files find the prefix from their own place, so the package stays
# right when installed with --prefix or moved.
file(RELATIVE_PATH pc_to_prefix /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
foreach(pc lanevm lanevm-core)
  if(pc STREQUAL "lanevm")
    set(pc_library lanevm)
    set(pc_description "OpenGL ES shaders run on the CPU by an interpreter, without a JIT")
  else()
    set(pc_library lanevm_core)
    set(pc_description "lanevm's core: programs compiled ahead of time (.lvm), run without the compiler")
  endif()
  configure_file(${CMAKE_CURRENT_LIST_DIR}/lanevm.pc.in ${PROJECT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
