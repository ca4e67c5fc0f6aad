add_subdirectory(cpm-dump)
