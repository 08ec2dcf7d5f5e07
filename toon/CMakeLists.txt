# inkwell::toon — cel and Gooch shading (one definition for the CPU relight ops and the
# GLSL forward pass: shaders/toon_shading.glsl is valid C++ with GLM), relighting of a
# G-buffer's normal pass, and the parameters of the toon and silhouette GL passes (here so that a
# build without GL knows them; silhouettes' image-space method takes filters' InkParams). GLM is
# header-only and PRIVATE.
find_path(INKWELL_GLM_INCLUDE_DIR glm/glm.hpp)
if(NOT INKWELL_GLM_INCLUDE_DIR)
  message(FATAL_ERROR "inkwell::toon needs GLM's headers (glm/glm.hpp; Debian: libglm-dev, scripts/setup.sh installs it)")
endif()
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/shaders/toon_shading.glsl INKWELL_TOON_SHADING_GLSL)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/shading_glsl.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/shading_glsl.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/toon_shading.glsl)

file(GLOB INKWELL_TOON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(inkwell_toon ${INKWELL_TOON_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/shading_glsl.cpp)
add_library(inkwell::toon ALIAS inkwell_toon)
set_target_properties(inkwell_toon PROPERTIES EXPORT_NAME toon OUTPUT_NAME inkwell_toon)
target_include_directories(inkwell_toon PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(inkwell_toon PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
target_include_directories(inkwell_toon SYSTEM PRIVATE ${INKWELL_GLM_INCLUDE_DIR})
target_link_libraries(inkwell_toon PUBLIC inkwell_gbuffer inkwell_filters inkwell_scene PRIVATE TBB::tbb)
inkwell_target_defaults(inkwell_toon)
