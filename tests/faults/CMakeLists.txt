# Fault injection (issue 8): the real `inkwell` under a full disk, a read-only folder, a
# SIGKILL mid-write, an address-space limit, damaged frames, and a GL context that cannot
# be created. Each test drives the CLI in a child process (fault_run.h).
inkwell_add_gtest(faults_io_tests
  LABELS faults cli gbuffer
  SOURCES disk_fault_test.cpp kill_test.cpp frames_fault_test.cpp memory_fault_test.cpp
  LIBS OpenImageIO::OpenImageIO)
add_dependencies(faults_io_tests inkwell)
if(TARGET inkwell_gl)
  inkwell_add_gtest(faults_gl_tests
    LABELS faults cli gl
    SOURCES gl_fault_test.cpp
    LIBS OpenImageIO::OpenImageIO)
  add_dependencies(faults_gl_tests inkwell)
endif()

# The CLI over a seeded table of hostile runs (hostile_cli.py's header lists the kinds and the
# promises checked on each): about 240 runs, 1-2 minutes on 2 cores.
add_test(NAME faults.hostile_cli
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hostile_cli.py $<TARGET_FILE:inkwell> --cases 240 --seed 1)
set_tests_properties(faults.hostile_cli PROPERTIES LABELS "faults;stability;cli" SKIP_RETURN_CODE 77 TIMEOUT 900
                     COST 50 ENVIRONMENT "${INKWELL_TEST_ENV}")
