# inkwell::gl's G-buffer pass and `inkwell render`: hand-derived unit tests, hard cases,
# render_file / CLI, and the golden depth match against Cycles on ../shared/data/scenes.
# Like tests/gl, the pass tests run once more under GALLIUM_DRIVER=softpipe (3.3 core).
if(TARGET inkwell_gl)
  inkwell_add_gtest(inkwell_render_tests LABELS gl render unit
    SOURCES gbuffer_pass_test.cpp gbuffer_pass_stability_test.cpp gbuffer_textures_test.cpp
    LIBS inkwell::gl inkwell::filters inkwell::scene)
  inkwell_add_gtest(inkwell_render_file_tests LABELS gl render cli
    SOURCES render_file_test.cpp
    LIBS inkwell::compositor inkwell::gl inkwell::scene)
  add_dependencies(inkwell_render_file_tests inkwell)  # the CLI under test
  inkwell_add_gtest(inkwell_render_golden_tests LABELS gl render golden
    SOURCES render_golden_test.cpp
    LIBS inkwell::gl inkwell::scene inkwell::gbuffer)
  # softpipe is ~15x slower than llvmpipe: the unit and hard-case tests, and one golden scene.
  add_test(NAME render_gbuffer_softpipe COMMAND inkwell_render_tests)
  add_test(NAME render_golden_softpipe COMMAND inkwell_render_golden_tests --gtest_filter=*/mechanical)
  set_tests_properties(render_gbuffer_softpipe render_golden_softpipe PROPERTIES ENVIRONMENT "GALLIUM_DRIVER=softpipe"
                       LABELS "gl;render;softpipe;driver_rerun" TIMEOUT 600)
endif()
