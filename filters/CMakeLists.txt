# inkwell::filters — edge kernels and ink lines. OpenCV is PRIVATE.
file(GLOB INKWELL_FILTERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(inkwell_filters ${INKWELL_FILTERS_SOURCES})
add_library(inkwell::filters ALIAS inkwell_filters)
set_target_properties(inkwell_filters PROPERTIES EXPORT_NAME filters OUTPUT_NAME inkwell_filters)
target_include_directories(inkwell_filters PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(inkwell_filters PUBLIC inkwell_gbuffer PRIVATE opencv_core opencv_imgproc TBB::tbb ${CMAKE_DL_LIBS})
# opencv_ximgproc is not linked: line_score.cpp opens it with dlopen on the first thinning (its
# dependencies cost every process 46 MiB and 0.13 s at start-up). Its headers are still used, and
# its soname (libopencv_ximgproc.so.406 for 4.6) comes from the library CMake found.
get_target_property(inkwell_ximgproc_soname opencv_ximgproc IMPORTED_SONAME_RELEASE)
if(NOT inkwell_ximgproc_soname)
  get_target_property(inkwell_ximgproc_soname opencv_ximgproc IMPORTED_SONAME)
endif()
if(NOT inkwell_ximgproc_soname)
  set(inkwell_ximgproc_soname "libopencv_ximgproc.so")  # the -dev package's link
endif()
target_compile_definitions(inkwell_filters PRIVATE INKWELL_XIMGPROC_SONAME="${inkwell_ximgproc_soname}")
target_include_directories(inkwell_filters SYSTEM PRIVATE $<TARGET_PROPERTY:opencv_ximgproc,INTERFACE_INCLUDE_DIRECTORIES>)
inkwell_target_defaults(inkwell_filters)
