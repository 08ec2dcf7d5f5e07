# inkwell::gl tests: context and error paths (gl unit), GLSL vs OpenCV parity (gl parity).
# The parity executable runs twice: on the default driver (llvmpipe) through discovered tests,
# and once more under GALLIUM_DRIVER=softpipe (the other software rasteriser) as one ctest entry.
if(TARGET inkwell_gl)
  inkwell_add_gtest(inkwell_gl_unit_tests LABELS gl unit
    SOURCES context_test.cpp blend_gl_test.cpp
    LIBS inkwell::gl inkwell::filters)
  inkwell_add_gtest(inkwell_gl_parity_tests LABELS gl parity
    SOURCES parity_test.cpp scene_parity_test.cpp
    LIBS inkwell::gl inkwell::filters OpenImageIO::OpenImageIO)
  # softpipe is ~15x slower than llvmpipe (bunny, 8 kernel settings x 2 planes: 36 s), so its
  # scene run takes one scene; the random planes run in full. Mesa 22.3's softpipe offers 3.3
  # core only: the test context asks for 3.3 there (gl_test_context.h).
  add_test(NAME gl_parity_softpipe COMMAND inkwell_gl_parity_tests --gtest_filter=GlParity.*)
  add_test(NAME gl_parity_softpipe_scene COMMAND inkwell_gl_parity_tests --gtest_filter=Scenes/GlSceneParity.*/bunny)
  set_tests_properties(gl_parity_softpipe gl_parity_softpipe_scene PROPERTIES ENVIRONMENT "GALLIUM_DRIVER=softpipe"
                       LABELS "gl;parity;softpipe" TIMEOUT 600)
endif()
