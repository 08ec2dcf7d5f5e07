# inkwell::gbuffer — planes, EXR I/O, pass presets, camera.
# OpenImageIO/OpenEXR and nlohmann-json are PRIVATE: no consumer sees them.
inkwell_add_module(gbuffer)
target_link_libraries(inkwell_gbuffer PRIVATE OpenImageIO::OpenImageIO OpenEXR::OpenEXR
                      nlohmann_json::nlohmann_json TBB::tbb)
