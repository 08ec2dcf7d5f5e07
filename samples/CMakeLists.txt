# Sample programs that use only inkwell's public headers.
add_subdirectory(embed)
add_subdirectory(host_renderer)
