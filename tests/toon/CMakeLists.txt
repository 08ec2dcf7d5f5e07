# inkwell::toon: shading functions (unit), band sweeps (sweep), relight ops (unit, error).
inkwell_add_gtest(inkwell_toon_tests LABELS toon unit
  SOURCES shading_test.cpp relight_test.cpp mesh_edges_test.cpp intersections_test.cpp pass_params_test.cpp
  LIBS inkwell::toon inkwell::gbuffer inkwell::scene)
