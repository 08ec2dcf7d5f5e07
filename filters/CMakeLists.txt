# inkwell::filters — edge kernels and ink lines. OpenCV is PRIVATE. The ink's per-pixel rules are
# shaders/ink_rules.glsl, compiled here as C++ (src/ink_rules.h) and handed to the GLSL passes as
# text (ink_rules_glsl()), like toon's shading.
inkwell_glsl_text(INKWELL_INK_RULES_GLSL ink_rules.glsl ink_rules_glsl.cpp rules_source)
inkwell_add_module(filters SOURCES ${rules_source})
target_link_libraries(inkwell_filters PUBLIC inkwell_gbuffer PRIVATE opencv_core opencv_imgproc opencv_ximgproc TBB::tbb)
target_include_directories(inkwell_filters PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
