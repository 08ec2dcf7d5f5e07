# GLSL ink detector (gl::detect_ink, gl::detect_ink_textures) against filters::detect_ink:
# every public scene x format x kernel, the hard cases, and the in-renderer texture path on a
# context the test creates itself (as a host would). Tolerances: README.md in this folder.
if(TARGET inkwell_gl)
  inkwell_add_gtest(inkwell_gl_ink_parity_tests LABELS gl parity WHOLE_SCENE "Scenes/*"
    SOURCES scene_parity_test.cpp hard_cases_parity_test.cpp
    LIBS inkwell::gl inkwell::filters inkwell::gbuffer OpenImageIO::OpenImageIO)
  # The host-texture tests drive GL themselves (OSMesa + glcorearb, like a renderer would).
  inkwell_add_gtest(inkwell_gl_ink_texture_tests LABELS gl parity
    SOURCES texture_path_test.cpp host_state_test.cpp
    LIBS inkwell::gl inkwell::filters inkwell::gbuffer OpenImageIO::OpenImageIO ${INKWELL_OSMESA_LIBRARY})
  target_include_directories(inkwell_gl_ink_texture_tests SYSTEM PRIVATE ${INKWELL_OSMESA_INCLUDE_DIR}
                             ${INKWELL_GLCOREARB_INCLUDE_DIR})
  # ink_lines backend=gl and `inkwell composite --backend` (the CLI runs as a child process).
  inkwell_add_gtest(inkwell_gl_ink_backend_tests LABELS gl compositor
    SOURCES backend_test.cpp
    LIBS inkwell::compositor)
  add_dependencies(inkwell_gl_ink_backend_tests inkwell)
  # softpipe is ~15x slower than llvmpipe: one small scene at one setting (the rgba8/sobel5 one is
  # another ~50 s there and runs on llvmpipe), the hard cases but the
  # sweep over every float exponent (95 s there; it runs on llvmpipe), and the texture path on
  # bunny once (bottom-up rows; its whole-image comparison takes ~6 min there and runs on
  # llvmpipe). Mesa 22.3's softpipe offers 3.3 core (the ink shaders are GLSL 330).
  add_test(NAME gl_ink_parity_softpipe COMMAND inkwell_gl_ink_parity_tests
           --gtest_filter=GlInkSmall.BunnyFloat32Sobel3:GlInkHardCases.*:-GlInkHardCases.WideFloatRangeAsPlanes)
  add_test(NAME gl_ink_textures_softpipe COMMAND inkwell_gl_ink_texture_tests
           --gtest_filter=GlInkTextures.PlanarBottomUpRowsUseTheFlippedViewRay)
  set_tests_properties(gl_ink_parity_softpipe gl_ink_textures_softpipe PROPERTIES
                       ENVIRONMENT "GALLIUM_DRIVER=softpipe" LABELS "gl;parity;softpipe;driver_rerun" TIMEOUT 900)
  # The longest runs start first (ctest -j orders by COST when a clean build has no timing yet).
  set_tests_properties(gl_ink_parity_softpipe PROPERTIES COST 200)
  # The float fallback of the crease turn (contexts without GL_ARB_gpu_shader_fp64), forced on
  # llvmpipe by hiding the extension; its tolerance is the looser one of README.md. The small
  # scene and the hard cases, and the mechanical scene at every format and kernel (whole_scene).
  # driver_rerun like the softpipe runs: the same host code as the default run, other GLSL.
  add_test(NAME gl_ink_parity_float_turns COMMAND inkwell_gl_ink_parity_tests
           --gtest_filter=GlInkSmall.*:GlInkHardCases.*)
  add_test(NAME gl_ink_parity_float_turns_scene COMMAND inkwell_gl_ink_parity_tests
           --gtest_filter=Scenes/GlInkScene.*/mechanical)
  set_tests_properties(gl_ink_parity_float_turns gl_ink_parity_float_turns_scene PROPERTIES
                       ENVIRONMENT "MESA_EXTENSION_OVERRIDE=-GL_ARB_gpu_shader_fp64;INKWELL_GL_INK_FLOAT_TURNS=1"
                       LABELS "gl;parity;driver_rerun" TIMEOUT 900)
  set_tests_properties(gl_ink_parity_float_turns_scene PROPERTIES LABELS "gl;parity;driver_rerun;whole_scene")
  # samples/host_renderer: the in-renderer API end to end.
  if(TARGET inkwell_host_ink)
    add_test(NAME samples.host_ink COMMAND inkwell_host_ink)
    set_tests_properties(samples.host_ink PROPERTIES LABELS "gl;unit" PASS_REGULAR_EXPRESSION "host_ink: ok")
  endif()
endif()
