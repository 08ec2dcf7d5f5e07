# The skeleton every module folder shares: one library, its public headers, its registration
# for install (InkwellInstall.cmake reads INKWELL_MODULES), and GLSL handed to GL as text.

# inkwell_add_module(<name> [SOURCES extra...]): inkwell_<name> (alias inkwell::<name>, exported
# as <name>) from src/*.cpp and the extra sources; include/ public (and installed), src/ private;
# the warnings and options of inkwell_target_defaults. The caller adds its dependencies.
function(inkwell_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES" ${ARGN})
  set(target inkwell_${name})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(${target} ${sources} ${M_SOURCES})
  add_library(inkwell::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  inkwell_target_defaults(${target})
  set_property(GLOBAL APPEND PROPERTY INKWELL_MODULES ${name})
endfunction()

# inkwell_glsl_text(<var> <shader> <template> <out>): the module's shaders/<shader> (GLSL that also
# compiles as C++) as the text @<var>@ of src/<template>.in, configured into the build folder;
# <out> is set to the generated source. A change to the shader re-runs CMake.
function(inkwell_glsl_text var shader template out)
  set(glsl ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader})
  file(READ ${glsl} ${var})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/${template}.in ${CMAKE_CURRENT_BINARY_DIR}/${template} @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${glsl})
  set(${out} ${CMAKE_CURRENT_BINARY_DIR}/${template} PARENT_SCOPE)
endfunction()
