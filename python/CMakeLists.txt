# The Python module `inkwell` (pybind11): the package python/inkwell/ with its extension
# _inkwell, assembled in <build>/python/inkwell so that PYTHONPATH=<build>/python imports it
# from the build tree; installed to lib/python3.X/dist-packages/inkwell beside the libraries.
# Built against Debian's /usr/bin/python3 (python3-dev, pybind11-dev) when it is there; off in
# the sanitizer build (an instrumented extension needs the sanitizer runtime preloaded into
# python, which ctest cannot arrange portably): the Release suite runs its tests.
set(INKWELL_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/inkwell)
# NO_EXTRAS: no -flto (GCC LTO objects are opaque to lld, our linker) and no strip.
pybind11_add_module(inkwell_python NO_EXTRAS src/module.cpp src/arrays.cpp src/errors.cpp)
set_target_properties(inkwell_python PROPERTIES OUTPUT_NAME _inkwell LIBRARY_OUTPUT_DIRECTORY ${INKWELL_PYTHON_DIR}
                      INSTALL_RPATH "$ORIGIN/../../../../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(inkwell_python PRIVATE inkwell_compositor inkwell_gbuffer)
inkwell_target_defaults(inkwell_python)
configure_file(inkwell/__init__.py ${INKWELL_PYTHON_DIR}/__init__.py COPYONLY)

set(INKWELL_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages/inkwell"
    CACHE STRING "where `cmake --install` puts the Python package (relative to the prefix)")
install(TARGETS inkwell_python LIBRARY DESTINATION ${INKWELL_PYTHON_INSTALL_DIR} COMPONENT python)
install(FILES inkwell/__init__.py DESTINATION ${INKWELL_PYTHON_INSTALL_DIR} COMPONENT python)
