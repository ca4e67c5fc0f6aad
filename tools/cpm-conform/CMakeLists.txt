find_package(CLI11 REQUIRED)
add_executable(cpm-conform main.cpp)
target_link_libraries(cpm-conform PRIVATE cpm_conform cpm_capture cpm_tools_common CLI11::CLI11)
install(TARGETS cpm-conform)
