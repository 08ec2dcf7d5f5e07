# inkwell::toon — cel and Gooch shading (one definition for the CPU relight ops and the
# GLSL forward pass: shaders/toon_shading.glsl is valid C++ with GLM), relighting of a
# G-buffer's normal pass, and the parameters of the toon and silhouette GL passes (here so that a
# build without GL knows them; silhouettes' image-space method takes filters' InkParams). GLM is
# header-only and PRIVATE.
inkwell_glsl_text(INKWELL_TOON_SHADING_GLSL toon_shading.glsl shading_glsl.cpp shading_source)
inkwell_add_module(toon SOURCES ${shading_source})
target_include_directories(inkwell_toon PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
target_include_directories(inkwell_toon SYSTEM PRIVATE ${INKWELL_GLM_INCLUDE_DIR})
target_link_libraries(inkwell_toon PUBLIC inkwell_gbuffer inkwell_filters inkwell_scene PRIVATE TBB::tbb)
