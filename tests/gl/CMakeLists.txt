# inkwell::gl tests: context and error paths (gl unit), GLSL vs OpenCV parity (gl parity).
# The parity executable runs twice: on the default driver (llvmpipe) through discovered tests,
# and once more under GALLIUM_DRIVER=softpipe (the other software rasteriser) as one ctest entry.
if(TARGET inkwell_gl)
  inkwell_add_gtest(inkwell_gl_unit_tests LABELS gl unit
    SOURCES context_test.cpp blend_gl_test.cpp
    LIBS inkwell::gl inkwell::filters)
  inkwell_add_gtest(inkwell_gl_parity_tests LABELS gl parity WHOLE_SCENE "Scenes/*" ALONE "GlParity.RendererMatchesGalliumDriver"
    SOURCES parity_test.cpp scene_parity_test.cpp
    LIBS inkwell::gl inkwell::filters OpenImageIO::OpenImageIO)
  # softpipe is ~15x slower than llvmpipe: the random-plane sweeps run every third case there
  # (INKWELL_GL_SWEEP_STRIDE: every shape, channel count and kernel still runs; 147 s for all of
  # them there, 50 for the third); llvmpipe runs every case, and the scenes (bunny alone took
  # ~6 min on softpipe). Mesa 22.3's softpipe offers 3.3 core only: the test context asks for 3.3
  # there (gl_test_context.h).
  add_test(NAME gl_parity_softpipe COMMAND inkwell_gl_parity_tests --gtest_filter=GlParity.*)
  set_tests_properties(gl_parity_softpipe PROPERTIES ENVIRONMENT "GALLIUM_DRIVER=softpipe;INKWELL_GL_SWEEP_STRIDE=3"
                       LABELS "gl;parity;softpipe;driver_rerun" TIMEOUT 600 COST 100)
endif()
