# libFuzzer targets (fuzz_*) and their replays.
#  - CPM_FUZZ=ON (clang: CC=clang-14 CXX=clang++-14): fuzz_<name> linked with
#    -fsanitize=fuzzer; the libraries they use are built with
#    -fsanitize=fuzzer-no-link,address,undefined (coverage + sanitizers).
#  - Ordinary build with tests: fuzz_<name>_replay (the same target with
#    replay_main.cpp instead of libFuzzer) replays fuzz/corpus/<name> and
#    fuzz/regressions/<name> as ctest tests, so a fixed bug stays fixed.
set(CPM_FUZZ_TARGETS decode decode_v1 decode_v2 jer capture physical roundtrip differential)
# fuzzer/FuzzedDataProvider.h (header only) is among clang's resource headers: ask clang where
# they are, else look where Debian's clang packages put them.
set(_fdp_hints "")
find_program(CPM_CLANG_EXECUTABLE NAMES clang-14 clang)
if(CPM_CLANG_EXECUTABLE)
  execute_process(COMMAND ${CPM_CLANG_EXECUTABLE} -print-resource-dir OUTPUT_VARIABLE _resource_dir
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  list(APPEND _fdp_hints "${_resource_dir}/include")
endif()
file(GLOB _fdp_paths LIST_DIRECTORIES true /usr/lib/llvm-*/lib/clang/*/include)
find_path(CPM_FUZZED_DATA_PROVIDER_INCLUDE fuzzer/FuzzedDataProvider.h HINTS ${_fdp_hints} PATHS ${_fdp_paths}
          NO_DEFAULT_PATH)
set(_clang_include "${CPM_FUZZED_DATA_PROVIDER_INCLUDE}")

if(_clang_include AND EXISTS ${_clang_include}/fuzzer/FuzzedDataProvider.h)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/include/fuzzer)
  file(CREATE_LINK ${_clang_include}/fuzzer/FuzzedDataProvider.h
       ${CMAKE_CURRENT_BINARY_DIR}/include/fuzzer/FuzzedDataProvider.h SYMBOLIC)
else()
  message(WARNING "FuzzedDataProvider.h not found (Debian: libclang-rt-14-dev); fuzz_roundtrip is left out")
  list(REMOVE_ITEM CPM_FUZZ_TARGETS roundtrip)
endif()

function(cpm_fuzz_sources name out_src out_defs)
  if(name MATCHES "^decode")
    set(${out_src} fuzz_decode.cpp PARENT_SCOPE)
    if(name STREQUAL "decode_v1")
      set(${out_defs} CPM_FUZZ_VERSION=1 PARENT_SCOPE)
    elseif(name STREQUAL "decode_v2")
      set(${out_defs} CPM_FUZZ_VERSION=2 PARENT_SCOPE)
    else()
      set(${out_defs} CPM_FUZZ_VERSION=0 PARENT_SCOPE)
    endif()
  else()
    set(${out_src} fuzz_${name}.cpp PARENT_SCOPE)
    set(${out_defs} "" PARENT_SCOPE)
  endif()
endfunction()

function(cpm_fuzz_link target)
  target_link_libraries(${target} PRIVATE cpm_codec cpm_capture cpm_physical cpm::testkit)
  if(target MATCHES "^fuzz_differential")
    # the asn1c oracle (codec/testkit: built with the tests and with CPM_FUZZ)
    target_link_libraries(${target} PRIVATE cpm::testkit_oracle)
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # FuzzedDataProvider.h is header-only; GCC cannot take clang's whole include
  # folder, so the replay builds see just that header through a link.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_include_directories(${target} SYSTEM PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include)
  endif()
endfunction()

if(CPM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CPM_FUZZ needs clang (CC=clang-14 CXX=clang++-14)")
  endif()
  # ClusterFuzzLite/OSS-Fuzz pass their own flags in CFLAGS/CXXFLAGS and the
  # engine in $LIB_FUZZING_ENGINE (.clusterfuzzlite/build.sh sets these two).
  set(CPM_FUZZ_ENGINE "-fsanitize=fuzzer" CACHE STRING "Link flags of the fuzzing engine")
  set(CPM_FUZZ_FLAGS "-fsanitize=fuzzer-no-link;-fsanitize=address,undefined;-fno-sanitize-recover=undefined;-fno-omit-frame-pointer"
      CACHE STRING "Coverage and sanitizer flags of the fuzzed code (empty when CXXFLAGS carry them)")
  # cpm_testkit_oracle: the C++ side of the asn1c oracle (fuzz_differential). The asn1c
  # C code under it is built without sanitizers and coverage (cmake/EtsiAsn1.cmake:
  # -fno-sanitize=all; with CPM_ASN1_REUSE_BUILD it is the reused build's GCC objects).
  foreach(lib cpm_codec cpm_capture cpm_physical cpm_testkit_oracle)
    target_compile_options(${lib} PRIVATE ${CPM_FUZZ_FLAGS})
    # whatever links an instrumented library (the tools too) needs the sanitizer runtimes
    target_link_options(${lib} INTERFACE ${CPM_FUZZ_FLAGS})
  endforeach()
  separate_arguments(_engine UNIX_COMMAND "${CPM_FUZZ_ENGINE}")
  foreach(name ${CPM_FUZZ_TARGETS})
    cpm_fuzz_sources(${name} src defs)
    add_executable(fuzz_${name} ${src})
    target_compile_definitions(fuzz_${name} PRIVATE ${defs})
    target_compile_options(fuzz_${name} PRIVATE ${CPM_FUZZ_FLAGS})
    target_link_options(fuzz_${name} PRIVATE ${_engine} ${CPM_FUZZ_FLAGS})
    cpm_fuzz_link(fuzz_${name})
  endforeach()
  # Every target at once (.clusterfuzzlite/build.sh builds this).
  list(TRANSFORM CPM_FUZZ_TARGETS PREPEND fuzz_ OUTPUT_VARIABLE _all)
  add_custom_target(cpm_fuzz_targets DEPENDS ${_all})
  if(TARGET fuzz_roundtrip)
    # Coverage of the codec, not of the generator that feeds it (roundtrip.ignorelist).
    target_compile_options(fuzz_roundtrip PRIVATE
                           -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/roundtrip.ignorelist)
  endif()
endif()

if(CPM_BUILD_TESTS AND NOT CPM_FUZZ)
  foreach(name ${CPM_FUZZ_TARGETS})
    cpm_fuzz_sources(${name} src defs)
    add_executable(fuzz_${name}_replay ${src} replay_main.cpp)
    target_compile_definitions(fuzz_${name}_replay PRIVATE ${defs})
    cpm_fuzz_link(fuzz_${name}_replay)
    set(_inputs)
    foreach(dir corpus regressions)
      if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${name})
        list(APPEND _inputs ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${name})
      endif()
    endforeach()
    if(_inputs)
      add_test(NAME fuzz_replay_${name} COMMAND fuzz_${name}_replay ${_inputs})
      set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS fuzz)
    endif()
  endforeach()
endif()
