# Line flicker along frame sequences (README.md here): the measure on hand-made frames, and the
# default ink on each rendered sequence (a folder with 0001/) against report/flicker.json.
add_test(NAME sequences.flicker_measure
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_flicker.py)
set_tests_properties(sequences.flicker_measure PROPERTIES LABELS "unit;sequences" ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
if(TARGET inkwell_python)
  file(GLOB INKWELL_SEQUENCE_FRAMES LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*/0001)
  foreach(first ${INKWELL_SEQUENCE_FRAMES})
    get_filename_component(sequence ${first} DIRECTORY)
    get_filename_component(name ${sequence} NAME)
    add_test(NAME golden.flicker.${name}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/flicker.py ${sequence}
                     --baseline ${PROJECT_SOURCE_DIR}/report/flicker.json)
    set_tests_properties(golden.flicker.${name} PROPERTIES LABELS "golden;sequences;python" TIMEOUT 300
                         ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;${INKWELL_TEST_ENV}")
  endforeach()
endif()
