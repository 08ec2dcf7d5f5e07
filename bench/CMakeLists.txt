# Benchmarks print figures; they are not tests (STYLE.md §7).
if(TARGET inkwell_gl)
  add_executable(inkwell_bench_gl_sobel gl_sobel_bench.cpp)
  target_link_libraries(inkwell_bench_gl_sobel PRIVATE inkwell::gl inkwell::filters)
  inkwell_target_defaults(inkwell_bench_gl_sobel)
endif()
