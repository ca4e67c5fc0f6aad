# Agreement with Wireshark: tshark 4.0 (Debian 12) dissects CPM v1, tshark 4.4
# (Debian 13, unpacked by scripts/setup-tshark44.sh, which .ci/run calls)
# dissects v2. A test whose tshark is missing is reported as skipped.
find_program(CPM_TSHARK tshark DOC "tshark for the CPM v1 agreement test (Debian 12: 4.0)")
set(CPM_TSHARK44 "$ENV{HOME}/.cache/cpm/tshark-4.4/tshark" CACHE FILEPATH
    "tshark 4.4 for the CPM v2 agreement test (scripts/setup-tshark44.sh)")
if(NOT CPM_TSHARK)
  set(CPM_TSHARK /usr/bin/tshark)
endif()
foreach(_v 1 2)
  if(_v EQUAL 1)
    set(_tshark ${CPM_TSHARK})
  else()
    set(_tshark ${CPM_TSHARK44})
  endif()
  add_test(NAME tshark_agreement_v${_v}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/agreement.sh ${_tshark} ${_v}
                   $<TARGET_FILE:cpm-dump> $<TARGET_FILE:cpm-craft> $<TARGET_FILE:cpm-random-corpus>
                   $<TARGET_FILE:cpm-bench-capture> ${CPM_INTEROP_DIR} ${CMAKE_CURRENT_BINARY_DIR}/agreement-v${_v})
  # cpm-dump --lenient on CPMs with out-of-range values: tshark shows the same values.
  add_test(NAME tshark_lenient_v${_v}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lenient_agreement.sh ${_tshark} ${_v} $<TARGET_FILE:cpm-dump>
                   $<TARGET_FILE:cpm-random-corpus> ${CMAKE_CURRENT_BINARY_DIR}/lenient-v${_v})
  set_tests_properties(tshark_agreement_v${_v} tshark_lenient_v${_v} PROPERTIES SKIP_RETURN_CODE 77 LABELS tshark)
endforeach()
