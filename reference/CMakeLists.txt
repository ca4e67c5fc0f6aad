add_subdirectory(generation)
add_subdirectory(estimation)
add_subdirectory(tracking)
