# Benchmarks print figures; they are not tests (STYLE.md §7).

# inkwell_add_bench(<name> <source> LIBS ... [SHARED_DATA] [SOURCE_DIR]): inkwell_bench_<name>;
# SHARED_DATA compiles in the ../shared/data path (INKWELL_BENCH_SHARED_DATA), SOURCE_DIR the
# repository's (INKWELL_BENCH_SOURCE_DIR, for samples/).
function(inkwell_add_bench name source)
  cmake_parse_arguments(B "SHARED_DATA;SOURCE_DIR" "" "LIBS" ${ARGN})
  set(target inkwell_bench_${name})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE ${B_LIBS})
  if(B_SHARED_DATA)
    get_filename_component(shared ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)
    target_compile_definitions(${target} PRIVATE INKWELL_BENCH_SHARED_DATA="${shared}")
  endif()
  if(B_SOURCE_DIR)
    target_compile_definitions(${target} PRIVATE INKWELL_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
  inkwell_target_defaults(${target})
endfunction()

if(TARGET inkwell_gl)
  inkwell_add_bench(gl_sobel gl_sobel_bench.cpp LIBS inkwell::gl inkwell::filters)
  # CPU detect_ink vs GLSL gl::detect_ink on the public scenes (total and upload / passes / readback).
  inkwell_add_bench(gl_ink gl_ink_bench.cpp LIBS inkwell::gl inkwell::filters inkwell::gbuffer)
  # gl::render_gbuffer per format and size (upload / draw / readback), on suzanne_trio if ../shared is there.
  inkwell_add_bench(gl_gbuffer gl_gbuffer_bench.cpp LIBS inkwell::gl inkwell::scene SHARED_DATA)
  # gl::render_silhouettes: F1 vs Freestyle and time per method on the public scenes at 960x540.
  inkwell_add_bench(silhouette silhouette_bench.cpp
                    LIBS inkwell::gl inkwell::toon inkwell::filters inkwell::gbuffer inkwell::scene SHARED_DATA)
  # gl::render_fur: image error vs 128 shells + fins, and time, per shell count and fins, with the
  # fill-rate floor in the same run (samples/scenes/bunny.json; no ../shared needed).
  inkwell_add_bench(fur fur_bench.cpp LIBS inkwell::gl inkwell::scene ${OpenCV_LIBS} SOURCE_DIR)
  target_include_directories(inkwell_bench_fur SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  # gl::render_toon per step, cel and Gooch, on samples/scenes/trio.json at 960x540.
  inkwell_add_bench(toon toon_bench.cpp LIBS inkwell::gl inkwell::scene SOURCE_DIR)
  # The lecture's chain in one graph (render_gbuffer -> ink_lines gl -> over render_toon) with its
  # values kept on the GPU vs read back after each GL node, per G-buffer format, on the sample trio.
  inkwell_add_bench(gpu_chain gpu_chain_bench.cpp LIBS inkwell::compositor SOURCE_DIR)
endif()
# The ink pass in memory vs the memory floor (memcpy of the bytes it reads and writes), one EXR.
inkwell_add_bench(ink_floor ink_floor_bench.cpp LIBS inkwell::compositor inkwell::filters inkwell::gbuffer)
# Ink from rgba16 / rgba8 planes (decode + ink) against float32, the encode apart, one EXR.
inkwell_add_bench(packed_ink packed_ink_bench.cpp LIBS inkwell::compositor inkwell::filters inkwell::gbuffer)
