# A renderer that already has an OpenGL context and runs inkwell's ink pass inside it
# (gl/host_context.h + gl/ink_gl.h). Works in two ways:
#  - inside the inkwell tree (when inkwell::gl is built), and
#  - standalone against an installed inkwell built with GL:
#    cmake -S samples/host_renderer -DCMAKE_PREFIX_PATH=<prefix>
# The sample stands in for the host, so it links OSMesa itself (inkwell keeps it PRIVATE).
cmake_minimum_required(VERSION 3.25)
project(inkwell_host_renderer_sample LANGUAGES CXX)
if(NOT TARGET inkwell::gl)
  find_package(inkwell CONFIG QUIET)
endif()
if(NOT INKWELL_OSMESA_LIBRARY)
  find_library(INKWELL_OSMESA_LIBRARY NAMES OSMesa OSMesa32 OSMesa16)
  find_path(INKWELL_OSMESA_INCLUDE_DIR GL/osmesa.h)
  find_path(INKWELL_GLCOREARB_INCLUDE_DIR GL/glcorearb.h)
endif()
if(TARGET inkwell::gl AND INKWELL_OSMESA_LIBRARY AND INKWELL_OSMESA_INCLUDE_DIR AND INKWELL_GLCOREARB_INCLUDE_DIR)
  add_executable(inkwell_host_ink host_ink.cpp)
  target_compile_features(inkwell_host_ink PRIVATE cxx_std_17)
  target_include_directories(inkwell_host_ink SYSTEM PRIVATE ${INKWELL_OSMESA_INCLUDE_DIR} ${INKWELL_GLCOREARB_INCLUDE_DIR})
  target_link_libraries(inkwell_host_ink PRIVATE inkwell::gl ${INKWELL_OSMESA_LIBRARY})
  # Run as a test from tests/gl_ink/CMakeLists.txt (samples.host_ink).
endif()
