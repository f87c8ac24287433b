# cmake --install: the public headers, liblanevm.so, the lanevm command,
# a CMake package (find_package(lanevm) gives lanevm::lanevm) and lanevm.pc.
include(CMakePackageConfigHelpers)

install(TARGETS lanevm_library EXPORT lanevmTargets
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

# lanevm.pc finds the prefix from its own place, so the package stays right
# when installed with --prefix or moved.
file(RELATIVE_PATH pc_to_prefix /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${CMAKE_CURRENT_LIST_DIR}/lanevm.pc.in ${PROJECT_BINARY_DIR}/lanevm.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/lanevm.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
