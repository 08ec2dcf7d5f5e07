# scene tests: mesh readers, sanitize, scene JSON (unit, error), and every mesh
# and Blender export in ../shared/data (golden; they skip without it, fail under CI=true).
inkwell_add_gtest(scene_unit_tests LABELS scene unit error
  SOURCES mesh_io_test.cpp sanitize_test.cpp scene_json_test.cpp blender_scene_test.cpp
  LIBS inkwell::scene)
# The golden test reads scene.json / camera.json with nlohmann itself (an independent
# reader of the expected values).
inkwell_add_gtest(scene_golden_tests LABELS scene golden
  SOURCES shared_data_test.cpp
  LIBS inkwell::scene nlohmann_json::nlohmann_json)
