# inkwell::compositor — graph, nodes, evaluation, JSON; and the `inkwell` CLI.
inkwell_add_module(compositor)
target_link_libraries(inkwell_compositor PUBLIC inkwell_gbuffer inkwell_filters inkwell_scene
                      PRIVATE inkwell_toon inkwell_fur nlohmann_json::nlohmann_json TBB::tbb)
# The GL backend (render verb, backend=gl on ink nodes) when inkwell::gl is built; without it
# those features answer with a clear error and everything else works.
if(TARGET inkwell_gl)
  target_link_libraries(inkwell_compositor PRIVATE inkwell_gl)
  target_compile_definitions(inkwell_compositor PRIVATE INKWELL_HAVE_GL=1)
endif()

file(GLOB INKWELL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(inkwell ${INKWELL_CLI_SOURCES})
target_link_libraries(inkwell PRIVATE inkwell_compositor CLI11::CLI11 TBB::tbb Threads::Threads
                      nlohmann_json::nlohmann_json)  # frame_runner.cpp: the per-frame JSON-lines log
inkwell_target_defaults(inkwell)
