# inkwell::fur — shells and fins: procedural shell/fin textures (seeded, bit-reproducible),
# loading a shell stack from image files, and the fur shading formulas written once in
# shaders/fur_shading.glsl (valid C++ with GLM, as toon's). GLM is header-only and PRIVATE;
# OpenImageIO is PRIVATE (gbuffer has no general RGBA reader, see src/load_shell_stack.cpp).
inkwell_glsl_text(INKWELL_FUR_SHADING_GLSL fur_shading.glsl fur_shading_glsl.cpp shading_source)
# inkwell_add_module applies inkwell_target_defaults: -ffp-contract=off among them keeps the
# textures bit-reproducible.
inkwell_add_module(fur SOURCES ${shading_source})
target_include_directories(inkwell_fur PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
target_include_directories(inkwell_fur SYSTEM PRIVATE ${INKWELL_GLM_INCLUDE_DIR})
target_link_libraries(inkwell_fur PUBLIC inkwell_gbuffer PRIVATE TBB::tbb OpenImageIO::OpenImageIO)
