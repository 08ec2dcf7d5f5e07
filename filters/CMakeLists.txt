# inkwell::filters — edge kernels and ink lines. OpenCV is PRIVATE. The ink's per-pixel rules are
# shaders/ink_rules.glsl, compiled here as C++ (src/ink_rules.h) and handed to the GLSL passes as
# text (ink_rules_glsl()), like toon's shading.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ink_rules.glsl INKWELL_INK_RULES_GLSL)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/ink_rules_glsl.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/ink_rules_glsl.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/ink_rules.glsl)

file(GLOB INKWELL_FILTERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(inkwell_filters ${INKWELL_FILTERS_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/ink_rules_glsl.cpp)
add_library(inkwell::filters ALIAS inkwell_filters)
set_target_properties(inkwell_filters PROPERTIES EXPORT_NAME filters OUTPUT_NAME inkwell_filters)
target_include_directories(inkwell_filters PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(inkwell_filters PUBLIC inkwell_gbuffer PRIVATE opencv_core opencv_imgproc opencv_ximgproc TBB::tbb)
target_include_directories(inkwell_filters PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
inkwell_target_defaults(inkwell_filters)
