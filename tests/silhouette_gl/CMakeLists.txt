# inkwell::gl's geometric silhouettes (render_silhouettes): explicit edges, biased back faces and
# the shell on hand-built spheres and cubes against analytic outlines, material boundaries on a
# split quad, hard cases, and the
# golden F1 of every public scene against Blender Freestyle.
if(TARGET inkwell_gl)
  inkwell_add_gtest(inkwell_silhouette_gl_tests SHARDS 2 LABELS gl toon unit WHOLE_SCENE "SilhouetteGolden.PublicScenesVsFreestyle"
    SOURCES silhouette_pass_test.cpp silhouette_pass_stability_test.cpp silhouette_material_test.cpp
            silhouette_intersection_test.cpp
            silhouette_golden_test.cpp
    LIBS inkwell::gl inkwell::toon inkwell::scene inkwell::filters inkwell::gbuffer)
  # softpipe offers GL 3.3 core only (geometry shaders included): the small tests once more there.
  add_test(NAME silhouette_gl_softpipe COMMAND inkwell_silhouette_gl_tests --gtest_filter=-SilhouetteGolden.*)
  set_tests_properties(silhouette_gl_softpipe PROPERTIES ENVIRONMENT "GALLIUM_DRIVER=softpipe"
                       LABELS "gl;toon;softpipe;driver_rerun" TIMEOUT 600)
endif()
