# Test suite: GoogleTest + CTest. Labels per module and per kind (STYLE.md §7):
#   modules: gbuffer filters compositor cli install
#   kinds:   unit error golden sweep corpus
# Tests that need ../shared/data look it up through INKWELL_SHARED_DATA; without it
# they skip (and fail under CI=true), see common/shared_data.h.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

get_filename_component(INKWELL_SHARED_DATA_DEFAULT ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)
set(INKWELL_SHARED_DATA ${INKWELL_SHARED_DATA_DEFAULT} CACHE PATH "Folder with the shared test data (scenes/, openexr-images/)")
set(INKWELL_TEST_ENV "INKWELL_SHARED_DATA=${INKWELL_SHARED_DATA}"
                     "INKWELL_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                     "INKWELL_CLI=$<TARGET_FILE:inkwell>")

# inkwell_add_gtest(<name> LABELS <module> <kind>... SOURCES <files>... LIBS <targets>...)
function(inkwell_add_gtest name)
  cmake_parse_arguments(T "" "" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  inkwell_target_defaults(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "${INKWELL_TEST_ENV}"
                       DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB INKWELL_TEST_SUBDIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${INKWELL_TEST_SUBDIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
