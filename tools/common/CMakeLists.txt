add_library(cpm_tools_common STATIC io.cpp)
target_include_directories(cpm_tools_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(cpm_tools_common PRIVATE -Wall -Wextra)
