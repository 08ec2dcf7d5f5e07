# A renderer's own CMake project builds against the *installed* inkwell:
# cmake --install into a temp prefix, then configure samples/embed standalone
# with find_package(inkwell), build it, run it.
add_test(NAME install.find_package_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.find_package_consumer PROPERTIES LABELS "install;compositor" TIMEOUT 600
                     RUN_SERIAL TRUE)
