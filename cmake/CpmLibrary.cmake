# cpm_add_library(<name> [INTERFACE] [EXPORT] [SOURCES src...])
#
# The one way this project defines a library: target cpm_<name> with the alias
# cpm::<name>; include/ as its public headers (in the build tree and, installed,
# under include/), src/ as its private ones; the project's warnings. EXPORT
# installs the library and its headers into the cpm package (find_package(cpm),
# cmake/cpmConfig.cmake.in), where it is cpm::<name> too.
include_guard(GLOBAL)
include(GNUInstallDirs)

function(cpm_add_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "INTERFACE;EXPORT" "" "SOURCES")
  set(target cpm_${name})
  if(arg_INTERFACE)
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  else()
    add_library(${target} ${arg_SOURCES})
    set(scope PUBLIC)
    target_compile_options(${target} PRIVATE -Wall -Wextra)
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/src)
      target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    endif()
  endif()
  add_library(cpm::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(${target} ${scope}
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(arg_EXPORT)
    install(TARGETS ${target} EXPORT cpmTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
            LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endfunction()
