# Fuzz targets: the EXR G-buffer loader, the graph JSON parser (with compile/run), the
# pass-name/channel mapping, the scene loader (scene JSON and OBJ) and the camera reader.
# See README.md.
#
# With INKWELL_FUZZ (clang; the asan preset) they are libFuzzer binaries that
# scripts/fuzz.sh runs. Without it they link replay_main.cpp and only replay
# files. Either way CTest replays the seed corpora and every saved crash
# (regressions/<target>/) through each target: label `fuzz`.
set(INKWELL_FUZZ_SEEDS ${CMAKE_BINARY_DIR}/fuzz-seeds)

# The seed corpora are gathered into the build tree (large binaries stay out of
# git); every replay test needs them first.
add_test(NAME fuzz.seeds COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gather_seeds.sh ${INKWELL_FUZZ_SEEDS})
set_tests_properties(fuzz.seeds PROPERTIES LABELS "fuzz" FIXTURES_SETUP inkwell_fuzz_seeds
                     ENVIRONMENT "${INKWELL_TEST_ENV}")

# inkwell_add_fuzz(<target> MAX_LEN <bytes> LABEL <module> LIBS <targets>...)
# MAX_LEN: the largest input fuzz.sh lets libFuzzer build; replays cut to it too.
function(inkwell_add_fuzz name)
  cmake_parse_arguments(F "" "MAX_LEN;LABEL" "LIBS" ${ARGN})
  set(exe fuzz_${name})
  add_executable(${exe} fuzz_${name}.cpp)
  target_link_libraries(${exe} PRIVATE ${F_LIBS})
  inkwell_target_defaults(${exe})
  if(INKWELL_FUZZ)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${exe} PRIVATE replay_main.cpp)
  endif()
  # -runs=0: libFuzzer executes every file of the given folders once and stops
  # (replay_main.cpp does the same); the first folder is the writable one.
  add_test(NAME fuzz.replay.${name}
           COMMAND ${exe} -runs=0 -max_len=${F_MAX_LEN} -timeout=60
                   ${INKWELL_FUZZ_SEEDS}/${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set_tests_properties(fuzz.replay.${name} PROPERTIES LABELS "fuzz;${F_LABEL}" TIMEOUT 900
                       FIXTURES_REQUIRED inkwell_fuzz_seeds ENVIRONMENT "${INKWELL_TEST_ENV}")
endfunction()

inkwell_add_fuzz(exr_loader MAX_LEN 262144 LABEL gbuffer
                 LIBS inkwell::gbuffer OpenImageIO::OpenImageIO OpenEXR::OpenEXR)
# It narrows OpenEXR's process-wide limits after gbuffer::install_exr_limits() (exr_io.h).
inkwell_add_fuzz(graph_json MAX_LEN 16384 LABEL compositor LIBS inkwell::compositor)
inkwell_add_fuzz(pass_mapping MAX_LEN 4096 LABEL gbuffer LIBS inkwell::gbuffer)
inkwell_add_fuzz(scene_json MAX_LEN 16384 LABEL scene LIBS inkwell::scene)
inkwell_add_fuzz(camera_json MAX_LEN 4096 LABEL gbuffer LIBS inkwell::gbuffer)
