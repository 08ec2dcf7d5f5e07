# Build options shared by every inkwell module.
option(INKWELL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(INKWELL_BUILD_SAMPLES "Build the sample programs" ON)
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

# inkwell_target_defaults(<target>): warnings and sanitizers for our own code
# only (third-party headers come in as SYSTEM through their imported targets).
function(inkwell_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(INKWELL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(INKWELL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Shared libraries keep OpenCV/OIIO PRIVATE for real: a consumer links only
# inkwell's own .so files and never sees their headers or symbols.
option(BUILD_SHARED_LIBS "Build inkwell's libraries as shared objects" ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
