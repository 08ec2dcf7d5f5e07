# inkwell::scene — meshes (OpenMesh: OBJ with o/usemtl groups, PLY, OFF, STL), scene JSON
# (cameras are gbuffer::Camera). OpenMesh and nlohmann-json are PRIVATE: no consumer sees them.
inkwell_add_module(scene)
target_link_libraries(inkwell_scene PUBLIC inkwell_gbuffer
                      PRIVATE $<BUILD_INTERFACE:OpenMeshCore> nlohmann_json::nlohmann_json)
