# inkwell::gl's toon forward pass (render_toon): CPU-vs-GLSL parity of the shading at pixel
# centres, G-buffer equality with render_gbuffer, hard cases, band sweeps, surface-angle
# silhouettes. Like tests/gl, the small tests run once more under GALLIUM_DRIVER=softpipe.
if(TARGET inkwell_gl)
  inkwell_add_gtest(inkwell_toon_gl_tests LABELS gl toon unit
    SOURCES toon_pass_test.cpp toon_pass_stability_test.cpp toon_textures_test.cpp
    LIBS inkwell::gl inkwell::toon inkwell::scene)
  inkwell_add_gtest(inkwell_render_toon_node_tests LABELS gl toon compositor
    SOURCES render_toon_node_test.cpp render_silhouettes_node_test.cpp
    LIBS inkwell::compositor inkwell::gl inkwell::scene)
  add_test(NAME toon_gl_softpipe COMMAND inkwell_toon_gl_tests)
  set_tests_properties(toon_gl_softpipe PROPERTIES ENVIRONMENT "GALLIUM_DRIVER=softpipe"
                       LABELS "gl;toon;softpipe;driver_rerun" TIMEOUT 600)
endif()
