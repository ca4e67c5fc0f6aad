# A project of its own that uses the installed cpm package: configure it with
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<install prefix>
# (scripts/test-consumer.sh does that against a staged install of the build).
cmake_minimum_required(VERSION 3.25)
project(cpm_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(cpm 0.1 REQUIRED)
add_executable(cpm-consumer main.cpp)
target_link_libraries(cpm-consumer PRIVATE cpm::codec)
