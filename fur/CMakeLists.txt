# inkwell::fur — shells and fins: procedural shell/fin textures (seeded, bit-reproducible),
# loading a shell stack from image files, and the fur shading formulas written once in
# shaders/fur_shading.glsl (valid C++ with GLM, as toon's). GLM is header-only and PRIVATE;
# OpenImageIO is PRIVATE (gbuffer has no general RGBA reader, see src/load_shell_stack.cpp).
find_path(INKWELL_GLM_INCLUDE_DIR glm/glm.hpp)
if(NOT INKWELL_GLM_INCLUDE_DIR)
  message(FATAL_ERROR "inkwell::fur needs GLM's headers (glm/glm.hpp; Debian: libglm-dev, scripts/setup.sh installs it)")
endif()
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/shaders/fur_shading.glsl INKWELL_FUR_SHADING_GLSL)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/fur_shading_glsl.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/fur_shading_glsl.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/fur_shading.glsl)

file(GLOB INKWELL_FUR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(inkwell_fur ${INKWELL_FUR_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/fur_shading_glsl.cpp)
add_library(inkwell::fur ALIAS inkwell_fur)
set_target_properties(inkwell_fur PROPERTIES EXPORT_NAME fur OUTPUT_NAME inkwell_fur)
target_include_directories(inkwell_fur PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(inkwell_fur PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
target_include_directories(inkwell_fur SYSTEM PRIVATE ${INKWELL_GLM_INCLUDE_DIR})
target_link_libraries(inkwell_fur PUBLIC inkwell_gbuffer PRIVATE TBB::tbb OpenImageIO::OpenImageIO)
inkwell_target_defaults(inkwell_fur)  # -ffp-contract=off among them: bit-reproducible textures
