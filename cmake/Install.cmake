# Install rules: the core library, its headers (under include/hublab, keeping
# their folders) and a CMake package, so that another project can write
#   find_package(hublab 0.1 REQUIRED)
#   target_link_libraries(my_program PRIVATE hublab::core)
# Eigen and (natively) nlohmann/json are found again by the package's config.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS hublab_core EXPORT hublabTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hublab
        FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/core/generated/api/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hublab/api)
if(NOT HUBLAB_BUILD_TOOLS AND EMSCRIPTEN)
  message(STATUS "hublab: installing the core for Emscripten")
endif()

set(HUBLAB_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hublab)
install(EXPORT hublabTargets NAMESPACE hublab:: DESTINATION ${HUBLAB_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hublabConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/hublabConfig.cmake INSTALL_DESTINATION ${HUBLAB_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hublabConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hublabConfig.cmake ${PROJECT_BINARY_DIR}/hublabConfigVersion.cmake
        DESTINATION ${HUBLAB_CMAKE_DIR})
