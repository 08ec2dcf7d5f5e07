# The stability suite (label `stability`): every numerical hard case named in the earlier issues,
# in one table (hard_cases.cpp: name, stage, input, expected value, derivation), run on the CPU
# and on both software GL drivers, ending with a summary line; and the graph fuzz (labels
# `stability` and `fuzz`). How to run and read them: README.md in this folder.
set(INKWELL_STABILITY_LIBS inkwell::compositor inkwell::filters inkwell::gbuffer inkwell::toon inkwell::fur
    inkwell::scene)
if(TARGET inkwell_gl)
  list(APPEND INKWELL_STABILITY_LIBS inkwell::gl)
endif()

# One process per driver (below), so that the summary line counts every case; not one ctest entry
# per case, which would run llvmpipe twice (43 s of process start-ups against 1.8 s).
inkwell_add_gtest(inkwell_stability_tests NO_DISCOVER LABELS stability filters toon fur gbuffer compositor gl
  SOURCES hard_cases.cpp cases_filters.cpp cases_ink.cpp cases_toon.cpp cases_silhouettes.cpp cases_fur.cpp
          cases_gbuffer.cpp cases_compositor.cpp
  LIBS ${INKWELL_STABILITY_LIBS})
if(TARGET inkwell_gl)
  target_compile_definitions(inkwell_stability_tests PRIVATE INKWELL_STABILITY_HAVE_GL=1)
  # The whole table in one process per driver: llvmpipe, and softpipe (Mesa 22.3: 3.3 core, all
  # our shaders are GLSL 330).
  add_test(NAME stability_llvmpipe COMMAND inkwell_stability_tests)
  add_test(NAME stability_softpipe COMMAND inkwell_stability_tests)
  set_tests_properties(stability_llvmpipe PROPERTIES ENVIRONMENT "GALLIUM_DRIVER=llvmpipe"
                       LABELS "stability;gl;llvmpipe" TIMEOUT 300)
  set_tests_properties(stability_softpipe PROPERTIES ENVIRONMENT "GALLIUM_DRIVER=softpipe"
                       LABELS "stability;gl;softpipe;driver_rerun" TIMEOUT 300)
else()
  # Without the GL module the GL cases report themselves skipped; the CPU cases still run here.
  add_test(NAME stability_cpu COMMAND inkwell_stability_tests)
  set_tests_properties(stability_cpu PROPERTIES LABELS "stability" TIMEOUT 300)
endif()

# Graph fuzz: a few thousand random graphs from the node registry, fixed seed (see the source for
# the environment variables that change seed and count).
inkwell_add_gtest(inkwell_graph_fuzz_tests LABELS stability fuzz compositor
  SOURCES graph_fuzz_test.cpp
  LIBS inkwell::compositor inkwell::gbuffer)
if(TARGET inkwell_gl)
  target_compile_definitions(inkwell_graph_fuzz_tests PRIVATE INKWELL_STABILITY_HAVE_GL=1)
endif()
