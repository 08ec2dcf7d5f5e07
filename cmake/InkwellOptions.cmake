# Build options shared by every inkwell module.
option(INKWELL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(INKWELL_BUILD_SAMPLES "Build the sample programs" ON)
option(INKWELL_BUILD_BENCH "Build the benchmarks (bench/; the sanitizer preset leaves them out)" ON)
option(INKWELL_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(INKWELL_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)

# LLVM's lld where the compiler can use it (scripts/setup.sh installs it): it links a test
# executable in ~0.2 s where GNU ld takes 2-3 s, and the suite has ~50 executables, built twice
# in CI (Release and asan).
option(INKWELL_USE_LLD "Link with lld when the compiler accepts -fuse-ld=lld" ON)
if(INKWELL_USE_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=lld" INKWELL_HAVE_LLD)
  if(INKWELL_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

# inkwell_target_defaults(<target>): warnings and sanitizers for our own code
# only (third-party headers come in as SYSTEM through their imported targets).
function(inkwell_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # No code here reads the floating-point exception flags. Without this GCC keeps every float
  # select (clamps, masks) as a branch, so their loops do not vectorise; values are unchanged
  # (no reassociation, no contraction: this is not -ffast-math). Clang assumes it already.
  target_compile_options(${target} PRIVATE -fno-trapping-math)
  # a * b + c stays two roundings: the filters' loops are compiled for several instruction sets
  # (filters/vector_isa.h), which must give the same values bit for bit; on a target with FMA
  # Clang would otherwise fuse (GCC does not in ISO C++ mode).
  target_compile_options(${target} PRIVATE -ffp-contract=off)
  if(INKWELL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # A sanitized library references the sanitizer runtimes (__asan_*, __ubsan_*,
  # __sanitizer_cov_*), which only an executable links in: say so in the exported
  # targets, so that a find_package(inkwell) consumer of such an install links them
  # too (with the same compiler: the runtimes are the compiler's).
  get_target_property(type ${target} TYPE)
  if(INKWELL_SANITIZE AND type MATCHES "LIBRARY")
    target_link_options(${target} INTERFACE -fsanitize=address,undefined)
  endif()
endfunction()

if(INKWELL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer (tests/fuzz/). Why in the same build as the sanitizers: one extra build
# (the asan preset, clang) serves both the sanitizer suite and the fuzzers. Every
# target gets libFuzzer's coverage counters (-fsanitize=fuzzer-no-link, resolved by
# the ASan runtime in ordinary executables, a few % slower); only the fuzz targets
# link libFuzzer's main (-fsanitize=fuzzer). Without INKWELL_FUZZ the fuzz targets
# are replay drivers with their own main (tests/fuzz/replay_main.cpp), so any
# compiler replays the seeds and regressions as ordinary CTest tests.
option(INKWELL_FUZZ "Build tests/fuzz/ as libFuzzer targets (clang, needs INKWELL_SANITIZE)" OFF)
if(INKWELL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "INKWELL_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "use the asan preset or -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(NOT INKWELL_SANITIZE)
    # The coverage hooks' fallbacks live in the sanitizer runtime; a fuzzer without
    # ASan would also miss the memory errors it is there to find.
    message(FATAL_ERROR "INKWELL_FUZZ needs INKWELL_SANITIZE=ON")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Shared libraries keep OpenCV/OIIO PRIVATE for real: a consumer links only
# inkwell's own .so files and never sees their headers or symbols.
option(BUILD_SHARED_LIBS "Build inkwell's libraries as shared objects" ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
