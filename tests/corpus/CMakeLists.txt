# Corpus test (STYLE.md §7): every file of openexr-images reads or is rejected
# with a message, under a memory limit and a timeout (see run_corpus.sh).
add_executable(inkwell_corpus_probe corpus_probe.cpp)
target_link_libraries(inkwell_corpus_probe PRIVATE inkwell::gbuffer CLI11::CLI11)
inkwell_target_defaults(inkwell_corpus_probe)

add_test(NAME gbuffer.corpus.openexr_images
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_corpus.sh $<TARGET_FILE:inkwell_corpus_probe>)
set_tests_properties(gbuffer.corpus.openexr_images PROPERTIES
                     LABELS "corpus;gbuffer" SKIP_RETURN_CODE 77 TIMEOUT 600 COST 200
                     ENVIRONMENT "${INKWELL_TEST_ENV}")
