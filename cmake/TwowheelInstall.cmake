# `cmake --install <build> --prefix <dir>`: the C++ package.
#   <dir>/include/twowheel/<layer>/*.hpp         the headers of every layer
#   <dir>/lib/libtwowheel_<layer>.a              one static library per layer
#   <dir>/lib/cmake/twowheel/                    twowheelConfig.cmake, its version file, the
#                                                exported targets twowheel::<layer> and
#                                                twowheel::twowheel (all layers), and the Eigen
#                                                finder the config calls
# A consumer: find_package(twowheel 0.1 REQUIRED) and target_link_libraries(app twowheel::twowheel)
# (tests/cpp/consumer builds one against an installed tree). Every rule here is in the install
# component `twowheel` (`cmake --install <build> --component twowheel`: the C++ package alone).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(TWOWHEEL_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/twowheel")
set(_twowheel_layers core model terrain observers control simulation)

foreach(layer IN LISTS _twowheel_layers)
  set_target_properties(twowheel_${layer} PROPERTIES EXPORT_NAME ${layer})
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/cpp/${layer}/include/"
          DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" COMPONENT twowheel FILES_MATCHING PATTERN "*.hpp")
endforeach()
list(TRANSFORM _twowheel_layers PREPEND twowheel_ OUTPUT_VARIABLE _twowheel_layer_targets)
install(TARGETS ${_twowheel_layer_targets} twowheel
        EXPORT twowheelTargets
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT twowheel
        INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(EXPORT twowheelTargets NAMESPACE twowheel:: DESTINATION "${TWOWHEEL_INSTALL_CMAKEDIR}"
        COMPONENT twowheel)

# The config records the Eigen this tree was built against, as a hint (not a requirement).
set(TWOWHEEL_BUILT_EIGEN3_DIR "${Eigen3_DIR}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/twowheelConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/twowheelConfig.cmake" INSTALL_DESTINATION "${TWOWHEEL_INSTALL_CMAKEDIR}")
# 0.x: a minor release may break the API, so only the same major.minor is compatible.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/twowheelConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/twowheelConfig.cmake"
              "${PROJECT_BINARY_DIR}/twowheelConfigVersion.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/TwowheelEigen.cmake"
        DESTINATION "${TWOWHEEL_INSTALL_CMAKEDIR}" COMPONENT twowheel)
