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
