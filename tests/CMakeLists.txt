# Test suite: GoogleTest + CTest. Labels per module and per kind (STYLE.md §7), e.g. ctest -L toon:
#   modules: gbuffer filters toon fur scene gl render compositor cli install
#   kinds:   unit error parity golden sweep stability corpus fuzz faults
#   size:    whole_scene (whole public scenes at full size: the sanitizer run leaves them out)
#   drivers: llvmpipe softpipe (the GL tests run again under GALLIUM_DRIVER=softpipe)
#            driver_rerun (the softpipe runs, and llvmpipe with doubles hidden: same host code
#            as the default run, other rasteriser or GLSL; the sanitizer run leaves them out)
# Tests that need ../shared/data look it up through INKWELL_SHARED_DATA; without it
# they skip (and fail under CI=true), see support/include/inkwell/test/shared_data.h.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

get_filename_component(INKWELL_SHARED_DATA_DEFAULT ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)
set(INKWELL_SHARED_DATA ${INKWELL_SHARED_DATA_DEFAULT} CACHE PATH "Folder with the shared test data (scenes/, openexr-images/)")
set(INKWELL_TEST_ENV "INKWELL_SHARED_DATA=${INKWELL_SHARED_DATA}"
                     "INKWELL_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                     "INKWELL_CLI=$<TARGET_FILE:inkwell>")

# Helpers shared by more than one test folder (<inkwell/test/...>): support/CMakeLists.txt.
add_subdirectory(support)

# How GoogleTest cases become ctest tests. Each test process pays for loading OpenImageIO's
# ~260 shared libraries before main (0.35-0.4 s here, nearly all of it symbol relocation in the
# dynamic loader), longer than most cases take: so by default each test executable runs as one
# ctest test (or SHARDS of them, GoogleTest's sharding), and a case that skips makes its run
# report "Skipped" (exit 77, tests/support/src/test_main.cpp), never "Passed".
# INKWELL_TEST_PER_CASE=ON registers every case on its own (gtest_discover_tests) instead, for
# `ctest -R Case` and per-case timings.
option(INKWELL_TEST_PER_CASE "one ctest test per GoogleTest case (slower: a process per case)" OFF)

# inkwell_add_gtest(<name> [NO_DISCOVER] LABELS <module> <kind>... [WHOLE_SCENE <gtest filter>]
#                   [SHARDS <n>] SOURCES <files>... LIBS <targets>...)
# NO_DISCOVER: build the binary only; the caller adds whole-binary tests (one process, e.g. per
# GL driver).
# WHOLE_SCENE: the test cases the filter selects (GoogleTest --gtest_filter syntax: globs, ':'
# between them) also get the label whole_scene: they run whole public scenes at full size, and
# every path they take also runs on small inputs elsewhere. They run as <name>.whole_scene.
# ALONE: cases (a gtest filter) that run as their own ctest test <name>.alone: one that may skip
# (a check this machine cannot make) so that its skip does not hide the others' passes.
# SHARDS: the executable's other cases run as n ctest tests <name>.0 ... (default 1: <name>).
function(inkwell_add_gtest name)
  cmake_parse_arguments(T "NO_DISCOVER" "WHOLE_SCENE;ALONE;SHARDS" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} inkwell_test_support inkwell_test_main GTest::gtest)
  inkwell_target_defaults(${name})
  # Test code (fixtures, assertions, reference loops) is built at -O1, the libraries it tests at
  # the build type's level: a test file builds in 60-70 % of its -O3 time (cli_test.cpp 7.8 s
  # against 11.1 s, ink_test.cpp 6.9 s against 12.9 s), and -ffp-contract=off keeps every
  # value the same at any level.
  if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
    target_compile_options(${name} PRIVATE -O1)
  endif()
  if(T_NO_DISCOVER)
    return()
  endif()
  if(INKWELL_TEST_PER_CASE)
    # Lists (several labels) do not survive gtest_discover_tests' PROPERTIES; set them
    # from a generated include that runs after discovery instead.
    gtest_discover_tests(${name} TEST_LIST ${name}_TESTS DISCOVERY_TIMEOUT 60)
    set(props ${CMAKE_CURRENT_BINARY_DIR}/${name}_properties.cmake)
    set(content "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${T_LABELS}\")\n")
    if(T_WHOLE_SCENE)
      # The filter as a regular expression: globs to .*, ':' to |, dots literal.
      string(REPLACE "." "[.]" re "${T_WHOLE_SCENE}")
      string(REPLACE "*" ".*" re "${re}")
      string(REPLACE ":" "|" re "${re}")
      string(APPEND content "  foreach(t IN LISTS ${name}_TESTS)\n    if(t MATCHES \"^(${re})$\")\n"
                            "      set_tests_properties(\${t} PROPERTIES LABELS \"${T_LABELS};whole_scene\")\n    endif()\n  endforeach()\n")
    endif()
    string(APPEND content "endif()\n")
    file(GENERATE OUTPUT ${props} CONTENT "${content}")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${props})
    return()
  endif()
  if(NOT T_SHARDS)
    set(T_SHARDS 1)
  endif()
  set(excluded "${T_WHOLE_SCENE}")
  if(T_ALONE)
    if(excluded)
      string(APPEND excluded ":")
    endif()
    string(APPEND excluded "${T_ALONE}")
  endif()
  set(rest "*")
  if(excluded)
    set(rest "-${excluded}")
  endif()
  math(EXPR last "${T_SHARDS} - 1")
  foreach(i RANGE ${last})
    set(test ${name})
    if(T_SHARDS GREATER 1)
      set(test ${name}.${i})
    endif()
    add_test(NAME ${test} COMMAND ${name} --gtest_filter=${rest})
    set_tests_properties(${test} PROPERTIES LABELS "${T_LABELS}" SKIP_RETURN_CODE 77
                         ENVIRONMENT "GTEST_TOTAL_SHARDS=${T_SHARDS};GTEST_SHARD_INDEX=${i};INKWELL_TEST_SKIP_CODE=77")
  endforeach()
  if(T_ALONE)
    add_test(NAME ${name}.alone COMMAND ${name} --gtest_filter=${T_ALONE})
    set_tests_properties(${name}.alone PROPERTIES LABELS "${T_LABELS}" SKIP_RETURN_CODE 77
                         ENVIRONMENT "INKWELL_TEST_SKIP_CODE=77")
  endif()
  if(T_WHOLE_SCENE)
    add_test(NAME ${name}.whole_scene COMMAND ${name} --gtest_filter=${T_WHOLE_SCENE})
    set_tests_properties(${name}.whole_scene PROPERTIES LABELS "${T_LABELS};whole_scene" SKIP_RETURN_CODE 77
                         ENVIRONMENT "INKWELL_TEST_SKIP_CODE=77")
  endif()
endfunction()

file(GLOB INKWELL_TEST_SUBDIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${INKWELL_TEST_SUBDIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT dir STREQUAL "${CMAKE_CURRENT_SOURCE_DIR}/support")
    add_subdirectory(${dir})
  endif()
endforeach()
