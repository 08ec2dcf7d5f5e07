cmake_minimum_required(VERSION 3.25)
project(inkwell VERSION 0.1.0 LANGUAGES CXX)

# Why: one place for the options every module shares (warnings, sanitizers,
# install layout); each module folder adds exactly one library target.
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(InkwellOptions)

find_package(OpenImageIO CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(gbuffer)
add_subdirectory(filters)
add_subdirectory(compositor)

if(INKWELL_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()
if(INKWELL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(InkwellInstall)
