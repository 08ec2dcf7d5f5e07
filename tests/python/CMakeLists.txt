# The Python module's pytest suite (python3-pytest), against the module in <build>/python and
# the CLI: test_module.py (about 10 s) and test_scene_sweep.py (the public scenes, label golden).
if(TARGET inkwell_python)
  set(env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "INKWELL_CLI=$<TARGET_FILE:inkwell>" ${INKWELL_TEST_ENV}
          "PYTHONDONTWRITEBYTECODE=1")
  add_test(NAME python.module
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_module.py)
  set_tests_properties(python.module PROPERTIES LABELS "python;compositor" ENVIRONMENT "${env}" TIMEOUT 300)
  add_test(NAME python.scene_sweep
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_scene_sweep.py)
  set_tests_properties(python.scene_sweep PROPERTIES LABELS "python;golden;sweep" ENVIRONMENT "${env}" TIMEOUT 600)
endif()
