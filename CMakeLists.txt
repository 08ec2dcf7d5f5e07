cmake_minimum_required(VERSION 3.25)
project(inkwell VERSION 0.1.0 LANGUAGES CXX)

# Why: one place for the options every module shares (warnings, sanitizers,
# install layout); each module folder adds exactly one library target.
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(InkwellOptions)
include(InkwellModule)

find_package(OpenImageIO CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc ximgproc)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)
# GLM, header-only: the shading GLSL of toon and fur also compiles as C++ with it.
find_path(INKWELL_GLM_INCLUDE_DIR glm/glm.hpp)
if(NOT INKWELL_GLM_INCLUDE_DIR)
  message(FATAL_ERROR "inkwell::toon and inkwell::fur need GLM's headers (glm/glm.hpp; Debian: libglm-dev, "
                      "scripts/setup.sh installs it)")
endif()

add_subdirectory(gbuffer)
add_subdirectory(filters)
add_subdirectory(scene)
add_subdirectory(toon)
add_subdirectory(fur)

# The GL module (offscreen OSMesa context, GLSL filters). Optional: without OSMesa the
# CPU paths build and test exactly as before.
option(INKWELL_WITH_GL "Build inkwell::gl (OpenGL 4.5 core through OSMesa)" ON)
if(INKWELL_WITH_GL)
  find_library(INKWELL_OSMESA_LIBRARY NAMES OSMesa OSMesa32 OSMesa16)
  find_path(INKWELL_OSMESA_INCLUDE_DIR GL/osmesa.h)
  find_path(INKWELL_GLCOREARB_INCLUDE_DIR GL/glcorearb.h)
  if(INKWELL_OSMESA_LIBRARY AND INKWELL_OSMESA_INCLUDE_DIR AND INKWELL_GLCOREARB_INCLUDE_DIR)
    message(STATUS "inkwell: GL module on (OSMesa: ${INKWELL_OSMESA_LIBRARY})")
    add_subdirectory(gl)
  else()
    message(WARNING "inkwell: OSMesa not found (libOSMesa, GL/osmesa.h, GL/glcorearb.h; Debian: "
                    "libosmesa6-dev): INKWELL_WITH_GL turned OFF, the GL module and its tests are skipped")
    set(INKWELL_WITH_GL OFF CACHE BOOL "Build inkwell::gl (OpenGL 4.5 core through OSMesa)" FORCE)
  endif()
endif()
add_subdirectory(compositor)

# The Python module (python/): pybind11 and Debian's Python 3 headers; skipped with a message
# when either is missing or in the sanitizer build (python/CMakeLists.txt says why).
option(INKWELL_WITH_PYTHON "Build the Python module inkwell (pybind11)" ON)
if(INKWELL_WITH_PYTHON AND NOT INKWELL_SANITIZE)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, whose numpy and pytest the tests use
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG)
  if(Python_FOUND AND pybind11_FOUND)
    message(STATUS "inkwell: Python module on (${Python_EXECUTABLE}, pybind11 ${pybind11_VERSION})")
    add_subdirectory(python)
  else()
    message(WARNING "inkwell: the Python module needs pybind11 and Python's headers (Debian: pybind11-dev "
                    "python3-dev; scripts/setup.sh installs them): skipped")
  endif()
endif()

if(INKWELL_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()
if(INKWELL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(INKWELL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(InkwellInstall)
