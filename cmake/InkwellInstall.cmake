# Install headers, libraries, the CLI and a CMake package so that a renderer's
# own project can `find_package(inkwell)` and link `inkwell::compositor`.
include(CMakePackageConfigHelpers)

# Every module inkwell_add_module made (InkwellModule.cmake), gl only where it was built.
get_property(INKWELL_INSTALLED_MODULES GLOBAL PROPERTY INKWELL_MODULES)
list(TRANSFORM INKWELL_INSTALLED_MODULES PREPEND inkwell_ OUTPUT_VARIABLE INKWELL_INSTALLED_LIBS)
install(TARGETS ${INKWELL_INSTALLED_LIBS}
        EXPORT inkwellTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS inkwell RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(module ${INKWELL_INSTALLED_MODULES})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/include/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()

set(INKWELL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/inkwell)
install(EXPORT inkwellTargets NAMESPACE inkwell:: DESTINATION ${INKWELL_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/inkwellConfig.cmake.in
  ${PROJECT_BINARY_DIR}/inkwellConfig.cmake INSTALL_DESTINATION ${INKWELL_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/inkwellConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/inkwellConfig.cmake
              ${PROJECT_BINARY_DIR}/inkwellConfigVersion.cmake
        DESTINATION ${INKWELL_CMAKE_DIR})
