# inkwell::gl — offscreen OpenGL 4.5 core context (OSMesa) and GLSL filters with CPU parity.
# OSMesa/GL are PRIVATE: no GL type in the public headers. Shaders are embedded at configure
# time (a change to gl/shaders/* re-runs CMake), so nothing is read from the tree at run time.
# Each file is embedded under its name: detail::shader_source("separable.frag").
file(GLOB INKWELL_GL_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.vert
     ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.frag ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl
     ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.geom)  # *.geom: silhouette_pass.cpp's line expansion
list(SORT INKWELL_GL_SHADERS)
set(INKWELL_SHADER_TABLE "")
foreach(shader ${INKWELL_GL_SHADERS})
  get_filename_component(shader_name ${shader} NAME)
  file(READ ${shader} shader_text)
  string(APPEND INKWELL_SHADER_TABLE "    {\"${shader_name}\", R\"inkwell_glsl(${shader_text})inkwell_glsl\"},\n")
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/shaders/embed.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/shaders_embedded.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${INKWELL_GL_SHADERS})

inkwell_add_module(gl SOURCES ${CMAKE_CURRENT_BINARY_DIR}/shaders_embedded.cpp)
target_include_directories(inkwell_gl SYSTEM PRIVATE ${INKWELL_OSMESA_INCLUDE_DIR} ${INKWELL_GLCOREARB_INCLUDE_DIR})
# libOSMesa is not linked: osmesa_context.cpp opens it with dlopen on the first context (it
# brings LLVM into the process; a CPU-only run never needs it). Its soname, from the library
# found above (libOSMesa.so -> libOSMesa.so.8.0.0 -> "libOSMesa.so.8"), is tried first.
get_filename_component(inkwell_osmesa_real "${INKWELL_OSMESA_LIBRARY}" REALPATH)
get_filename_component(inkwell_osmesa_file "${inkwell_osmesa_real}" NAME)
string(REGEX MATCH "^lib[^.]+\\.so(\\.[0-9]+)?" inkwell_osmesa_soname "${inkwell_osmesa_file}")
if(NOT inkwell_osmesa_soname)
  set(inkwell_osmesa_soname "libOSMesa.so.8")
endif()
target_compile_definitions(inkwell_gl PRIVATE INKWELL_OSMESA_SONAME="${inkwell_osmesa_soname}")
target_link_libraries(inkwell_gl PUBLIC inkwell_gbuffer inkwell_filters inkwell_scene PRIVATE ${CMAKE_DL_LIBS})
target_link_libraries(inkwell_gl PUBLIC inkwell_toon)  # toon_pass.cpp: the shared cel/Gooch GLSL
target_link_libraries(inkwell_gl PUBLIC inkwell_fur)   # fur_pass.cpp: textures and the shared fur GLSL
