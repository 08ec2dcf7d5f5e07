# inkwell::gbuffer — planes, EXR I/O, pass presets, camera.
# OpenImageIO/OpenEXR and nlohmann-json are PRIVATE: no consumer sees them.
file(GLOB INKWELL_GBUFFER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(inkwell_gbuffer ${INKWELL_GBUFFER_SOURCES})
add_library(inkwell::gbuffer ALIAS inkwell_gbuffer)
set_target_properties(inkwell_gbuffer PROPERTIES EXPORT_NAME gbuffer OUTPUT_NAME inkwell_gbuffer)
target_include_directories(inkwell_gbuffer PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(inkwell_gbuffer PRIVATE OpenImageIO::OpenImageIO OpenEXR::OpenEXR
                      nlohmann_json::nlohmann_json TBB::tbb)
inkwell_target_defaults(inkwell_gbuffer)
