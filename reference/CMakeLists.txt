add_subdirectory(generation)
add_subdirectory(estimation)
