# cmake --install: headers, libraries, a CMake package (find_package(Tumble) gives Tumble::engine and
# Tumble::classic) and a pkg-config file tumble.pc.
include(CMakePackageConfigHelpers)

set(TUMBLE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Tumble)
install(EXPORT TumbleTargets NAMESPACE Tumble:: DESTINATION ${TUMBLE_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/TumbleConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/TumbleConfig.cmake INSTALL_DESTINATION ${TUMBLE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/TumbleConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/TumbleConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/TumbleConfigVersion.cmake
    DESTINATION ${TUMBLE_CMAKE_DIR})

file(RELATIVE_PATH TUMBLE_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
configure_file(${CMAKE_CURRENT_LIST_DIR}/tumble.pc.in ${CMAKE_CURRENT_BINARY_DIR}/tumble.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tumble.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
