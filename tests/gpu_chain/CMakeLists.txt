# Graph values that stay on the GPU: render_gbuffer -> ink_lines(backend=gl) -> over render_toon
# with nothing read back before the output, against the same graph with read-backs.
if(TARGET inkwell_gl)
  inkwell_add_gtest(inkwell_gpu_chain_tests LABELS gl compositor
    SOURCES gpu_chain_test.cpp
    LIBS inkwell::compositor)
endif()
