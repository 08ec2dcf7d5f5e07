# A renderer's own project linking inkwell. Works in two ways:
#  - inside the inkwell tree (targets exist already), and
#  - standalone against an installed inkwell: cmake -S samples/embed -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.25)
project(inkwell_embed_sample LANGUAGES CXX)
if(NOT TARGET inkwell::compositor)
  find_package(inkwell CONFIG REQUIRED)
endif()
add_executable(embed_ink embed_ink.cpp)
target_compile_features(embed_ink PRIVATE cxx_std_17)
target_link_libraries(embed_ink PRIVATE inkwell::compositor)
