# inkwell::filters — edge kernels and ink lines. OpenCV is PRIVATE.
file(GLOB INKWELL_FILTERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(inkwell_filters ${INKWELL_FILTERS_SOURCES})
add_library(inkwell::filters ALIAS inkwell_filters)
set_target_properties(inkwell_filters PROPERTIES EXPORT_NAME filters OUTPUT_NAME inkwell_filters)
target_include_directories(inkwell_filters PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(inkwell_filters PUBLIC inkwell_gbuffer PRIVATE opencv_core opencv_imgproc opencv_ximgproc TBB::tbb)
inkwell_target_defaults(inkwell_filters)
