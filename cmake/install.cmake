# The package config: `cmake --install` puts lib/cmake/morph/ beside the
# libraries and headers that engine/, io/ and vk/ install, and a consumer's
# find_package(morph) gets the imported targets morph::engine (the CPU
# engine), morph::io (file formats) and morph::vk (the embeddable Vulkan
# evaluator; no loader, no volk).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(MORPH_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/morph)
install(EXPORT morphTargets NAMESPACE morph:: DESTINATION ${MORPH_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/morphConfig.cmake.in
  ${PROJECT_BINARY_DIR}/morphConfig.cmake
  INSTALL_DESTINATION ${MORPH_INSTALL_CMAKEDIR})
# 0.x: a minor version may break the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/morphConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/morphConfig.cmake ${PROJECT_BINARY_DIR}/morphConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/morph_cholmod.cmake
  DESTINATION ${MORPH_INSTALL_CMAKEDIR})
