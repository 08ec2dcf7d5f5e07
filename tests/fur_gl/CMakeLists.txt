# inkwell::gl's fur pass (render_fur): the shared fur formulas in GLSL vs a double reference
# (llvmpipe, and softpipe again), the lecture's draw loop as GL reports its state, monotone
# coverage, fins; the render_fur node (only when called for) and the fur sample.
if(TARGET inkwell_gl)
  inkwell_add_gtest(inkwell_fur_gl_tests LABELS gl fur unit
    SOURCES fur_formulas_gl_test.cpp fur_pass_test.cpp fur_reference_test.cpp
    LIBS inkwell::gl inkwell::fur inkwell::scene)
  inkwell_add_gtest(inkwell_fur_node_tests LABELS gl fur compositor
    SOURCES fur_node_test.cpp
    LIBS inkwell::compositor inkwell::fur)
  add_test(NAME fur_gl_softpipe COMMAND inkwell_fur_gl_tests)
  set_tests_properties(fur_gl_softpipe PROPERTIES ENVIRONMENT "GALLIUM_DRIVER=softpipe"
                       LABELS "gl;fur;softpipe;driver_rerun" TIMEOUT 600)
endif()
