add_subdirectory(common)
add_subdirectory(capture)
add_subdirectory(cpm-craft)
add_subdirectory(cpm-dump)
# cpm-bench-capture writes the benchmark capture; the CLI tests use it too.
add_subdirectory(bench)
if(CPM_BUILD_TESTS)
  add_subdirectory(test)
endif()
