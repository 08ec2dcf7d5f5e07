# inkwell::scene — meshes (OpenMesh: OBJ with o/usemtl groups, PLY, OFF, STL), scene JSON
# (cameras are gbuffer::Camera). OpenMesh and nlohmann-json are PRIVATE: no consumer sees them.
file(GLOB INKWELL_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(inkwell_scene ${INKWELL_SCENE_SOURCES})
add_library(inkwell::scene ALIAS inkwell_scene)
set_target_properties(inkwell_scene PROPERTIES EXPORT_NAME scene OUTPUT_NAME inkwell_scene)
target_include_directories(inkwell_scene PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(inkwell_scene PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(inkwell_scene PUBLIC inkwell_gbuffer
                      PRIVATE $<BUILD_INTERFACE:OpenMeshCore> nlohmann_json::nlohmann_json)
inkwell_target_defaults(inkwell_scene)
