# The installed CMake package (find_package(jamdem) → jamdem::jamdem) and pkg-config file.
include(CMakePackageConfigHelpers)
set(JAMDEM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/jamdem)
install(EXPORT jamdemTargets NAMESPACE jamdem:: DESTINATION ${JAMDEM_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/jamdemConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/jamdemConfig.cmake INSTALL_DESTINATION ${JAMDEM_CMAKE_DIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/jamdemConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/jamdemConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/jamdemConfigVersion.cmake DESTINATION ${JAMDEM_CMAKE_DIR})
# The .pc file finds the prefix from its own place, so an install with --prefix works too.
file(RELATIVE_PATH JAMDEM_PC_TO_PREFIX /root/${CMAKE_INSTALL_LIBDIR}/pkgconfig /root)
configure_file(${CMAKE_CURRENT_LIST_DIR}/jamdem.pc.in ${CMAKE_CURRENT_BINARY_DIR}/jamdem.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/jamdem.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
