# Line flicker along frame sequences (README.md here): the measure on hand-made frames, and the
# default ink on the rendered sequences against report/flicker.json.
add_test(NAME sequences.flicker_measure
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_flicker.py)
set_tests_properties(sequences.flicker_measure PROPERTIES LABELS "unit;sequences" ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
if(TARGET inkwell_python)
  add_test(NAME golden.flicker
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/flicker.py ${CMAKE_CURRENT_SOURCE_DIR}/orbit_trio
                   --baseline ${PROJECT_SOURCE_DIR}/report/flicker.json)
  set_tests_properties(golden.flicker PROPERTIES LABELS "golden;sequences;python" TIMEOUT 300
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
endif()
