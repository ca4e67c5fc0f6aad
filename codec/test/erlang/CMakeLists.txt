# Independent cross-check with Erlang/OTP's asn1 application (UPER, `erlc -buper`).
#
#   erlang_interop_vectors      decode + re-encode every CPM in CPM_INTEROP_DIR with
#                               Erlang and compare the bytes (cpm_oracle.escript).
#   cpm_add_erlang_random_test  (function) the same over the random messages of a
#                               generator program, see below.
#   erlang_cdd4_cpm_dump        CPM v2 vectors of the CDD 4.x dialect (and CDD 3.1 mirror
#                               cases) built and encoded by Erlang (make_cdd4_vectors.escript),
#                               read by cpm-dump with --cdd 2.4.1, 2.1.1 and auto, compared
#                               with Erlang's JER, re-encoded byte for byte; and cpm-craft,
#                               given Erlang's JER, writes Erlang's bytes (run_cdd4_vectors.sh).
#   erlang_cdd4_vectors_selftest_detects
#                               the same script driven by fake_cpm_dump.py (a stand-in that
#                               answers from the generator's files, with one value changed):
#                               the comparison must report the mismatch.
#
# Erlang needs small, wire-format preserving changes to the ETSI modules; they are
# in erlang-modules.patch (applied by the oracle to copies in its work dir).
# Nothing is defined (besides a no-op function) when erl/erlc/escript or the asn1
# application are missing.

find_program(CPM_ERL_EXECUTABLE erl)
find_program(CPM_ERLC_EXECUTABLE erlc)
find_program(CPM_ESCRIPT_EXECUTABLE escript)
find_program(CPM_SH_EXECUTABLE sh)

set(_cpm_erlang_ok FALSE)
if(CPM_ERL_EXECUTABLE AND CPM_ERLC_EXECUTABLE AND CPM_ESCRIPT_EXECUTABLE AND CPM_SH_EXECUTABLE)
  execute_process(
    COMMAND "${CPM_ERL_EXECUTABLE}" -noshell -eval
            "case code:lib_dir(asn1) of {error, _} -> halt(1); _ -> halt(0) end."
    RESULT_VARIABLE _cpm_erlang_asn1_rc OUTPUT_QUIET ERROR_QUIET TIMEOUT 60)
  if(_cpm_erlang_asn1_rc EQUAL 0)
    set(_cpm_erlang_ok TRUE)
  else()
    message(STATUS "Erlang found but its asn1 application is missing (Debian: erlang-asn1): "
                   "Erlang cross-check tests not defined")
  endif()
else()
  message(STATUS "erl/erlc/escript not found (Debian: erlang-base erlang-asn1): "
                 "Erlang cross-check tests not defined")
endif()

# The ETSI modules: prefer the sha256-verified copies asn1/CMakeLists.txt made in the
# build tree, else CPM_ETSI_ASN1_DIR, else the sibling shared folder.
if(NOT CPM_ERLANG_ASN1_DIR)
  if(EXISTS "${PROJECT_BINARY_DIR}/asn1/etsi/v1" AND EXISTS "${PROJECT_BINARY_DIR}/asn1/etsi/v2")
    set(CPM_ERLANG_ASN1_DIR "${PROJECT_BINARY_DIR}/asn1/etsi")
  elseif(CPM_ETSI_ASN1_DIR)
    set(CPM_ERLANG_ASN1_DIR "${CPM_ETSI_ASN1_DIR}")
  else()
    get_filename_component(CPM_ERLANG_ASN1_DIR "${PROJECT_SOURCE_DIR}/../shared/etsi-asn1" ABSOLUTE)
  endif()
endif()
if(NOT DEFINED CPM_INTEROP_DIR)
  get_filename_component(CPM_INTEROP_DIR "${PROJECT_SOURCE_DIR}/../shared/interop" ABSOLUTE)
endif()

# Used by the function below, which runs in the caller's directory scope.
set(CPM_ERLANG_OK ${_cpm_erlang_ok} CACHE INTERNAL "")
set(CPM_ERLANG_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}" CACHE INTERNAL "")
set(CPM_ERLANG_WORK_DIR "${CMAKE_CURRENT_BINARY_DIR}/modules" CACHE INTERNAL "")
set(CPM_ERLANG_ASN1_DIR_USED "${CPM_ERLANG_ASN1_DIR}" CACHE INTERNAL "")

# cpm_add_erlang_random_test(NAME VERSION GENERATOR_TARGET FORM)
#   VERSION: 1 or 2 (v1/v2 accepted); FORM: with-extension-bit or without-extension-bit
#   (the v2 cpmContainers length form, passed to both the generator and the oracle;
#   the oracle ignores it for v1).
# The test runs `GENERATOR --version V --count 300 --seed 7 --cpm-containers-length FORM
# --out DIR` (writing DIR/NNNN.uper), then the oracle over DIR/*.uper (run_random.sh).
function(cpm_add_erlang_random_test NAME VERSION GENERATOR_TARGET FORM)
  if(NOT CPM_ERLANG_OK)
    message(STATUS "Erlang cross-check unavailable: test ${NAME} not defined")
    return()
  endif()
  string(REGEX REPLACE "^v" "" _v "${VERSION}")
  if(NOT _v MATCHES "^[12]$")
    message(FATAL_ERROR "cpm_add_erlang_random_test(${NAME}): VERSION must be 1 or 2, got ${VERSION}")
  endif()
  if(NOT FORM MATCHES "^(with|without)-extension-bit$")
    message(FATAL_ERROR "cpm_add_erlang_random_test(${NAME}): FORM must be with-extension-bit "
                        "or without-extension-bit, got ${FORM}")
  endif()
  add_test(NAME ${NAME}
    COMMAND "${CPM_SH_EXECUTABLE}" "${CPM_ERLANG_SOURCE_DIR}/run_random.sh"
            "$<TARGET_FILE:${GENERATOR_TARGET}>" ${_v} ${FORM}
            "${CMAKE_CURRENT_BINARY_DIR}/erlang-random/${NAME}"
            "${CPM_ESCRIPT_EXECUTABLE}" "${CPM_ERLANG_SOURCE_DIR}/cpm_oracle.escript"
            "${CPM_ERLANG_ASN1_DIR_USED}" "${CPM_ERLANG_WORK_DIR}")
  set_tests_properties(${NAME} PROPERTIES TIMEOUT 900 LABELS "erlang;random")
endfunction()

if(NOT _cpm_erlang_ok)
  return()
endif()

# ---------------------------------------------------------------------------
# CDD 4.x vectors (make_cdd4_vectors.escript + run_cdd4_vectors.sh). They need
# cdd-v2.2.1/ and cdd-v2.4.1/ beside v2/: in the build tree's copy if it has them,
# else in the shared etsi-asn1 folder.
find_program(CPM_PYTHON3_EXECUTABLE python3)
set(_cpm_cdd4_asn1_dir "")
get_filename_component(_cpm_shared_etsi "${PROJECT_SOURCE_DIR}/../shared/etsi-asn1" ABSOLUTE)
foreach(_d IN ITEMS "${CPM_ERLANG_ASN1_DIR}" "${CPM_ETSI_ASN1_DIR}" "${_cpm_shared_etsi}")
  if(NOT _cpm_cdd4_asn1_dir AND _d AND EXISTS "${_d}/v2/ETSI-ITS-CDD.asn"
     AND EXISTS "${_d}/cdd-v2.2.1/ETSI-ITS-CDD.asn" AND EXISTS "${_d}/cdd-v2.4.1/ETSI-ITS-CDD.asn")
    set(_cpm_cdd4_asn1_dir "${_d}")
  endif()
endforeach()
if(NOT CPM_PYTHON3_EXECUTABLE OR NOT _cpm_cdd4_asn1_dir)
  message(STATUS "python3 or the CDD V2.2.1/V2.4.1 modules not found: CDD 4.x vector tests not defined")
  set(_cpm_cdd4_skip TRUE)
endif()
if(NOT _cpm_cdd4_skip)
  set(_cpm_cdd4_env "ESCRIPT=${CPM_ESCRIPT_EXECUTABLE}" "PYTHON=${CPM_PYTHON3_EXECUTABLE}")
  # The same with a stand-in that adds 1 to a number: the test must report mismatches.
  # (--no-oracle: Erlang's own re-decoding of the vectors is checked by erlang_cdd4_cpm_dump.)
  add_test(NAME erlang_cdd4_vectors_selftest_detects
    COMMAND "${CPM_SH_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/run_cdd4_vectors.sh"
            "${CMAKE_CURRENT_SOURCE_DIR}/fake_cpm_dump.py"
            "${CMAKE_CURRENT_BINARY_DIR}/cdd4-vectors/selftest-detects"
            "${_cpm_cdd4_asn1_dir}" "${CPM_ERLANG_WORK_DIR}" 2.4.1)
  set_tests_properties(erlang_cdd4_vectors_selftest_detects PROPERTIES TIMEOUT 900 LABELS "erlang;cdd4"
    ENVIRONMENT "${_cpm_cdd4_env};FAKE_CPM_DUMP_BREAK=value;CDD4_RUNS=default;CDD4_GENERATOR_ARGS=--cpm-containers-length without-extension-bit --no-oracle"
    PASS_REGULAR_EXPRESSION "FAIL: mismatch .*expected [0-9]+, got [0-9]+.*[0-9]+ passed, [1-9][0-9]* failed")
  # cpm-dump is defined later (tools/), so no if(TARGET) here: the generator
  # expression fails the generate step if it does not exist.
  add_test(NAME erlang_cdd4_cpm_dump
    COMMAND "${CPM_SH_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/run_cdd4_vectors.sh"
            "$<TARGET_FILE:cpm-dump>"
            "${CMAKE_CURRENT_BINARY_DIR}/cdd4-vectors/cpm-dump"
            "${_cpm_cdd4_asn1_dir}" "${CPM_ERLANG_WORK_DIR}" 2.4.1)
  set_tests_properties(erlang_cdd4_cpm_dump PROPERTIES TIMEOUT 900 LABELS "erlang;cdd4;interop"
    ENVIRONMENT "${_cpm_cdd4_env};CPM_DUMP_DEFAULT_CDD=detect;CPM_CRAFT=$<TARGET_FILE:cpm-craft>")
endif()

# The interop vectors, split by version from their first octet (ItsPduHeader
# protocolVersion: 1 or 2).
file(GLOB _cpm_vectors CONFIGURE_DEPENDS "${CPM_INTEROP_DIR}/*.uper")
set(_cpm_v1 "")
set(_cpm_v2 "")
foreach(f IN LISTS _cpm_vectors)
  file(READ "${f}" _first LIMIT 1 HEX)
  if(_first STREQUAL "01")
    string(APPEND _cpm_v1 " '${f}'")
  elseif(_first STREQUAL "02")
    string(APPEND _cpm_v2 " '${f}'")
  else()
    message(WARNING "${f}: first octet 0x${_first} is neither protocolVersion 1 nor 2; not checked with Erlang")
  endif()
endforeach()
if(NOT _cpm_v1 AND NOT _cpm_v2)
  message(STATUS "No interop vectors in ${CPM_INTEROP_DIR}: erlang_interop_vectors not defined")
  return()
endif()

# The v2 vectors use the cpmContainers length WITHOUT the extension bit (SOURCES.md;
# Erlang rejects both when it reads the list as written), so the v2 run compiles the
# Erlang copy with a non-extensible list. Both runs always execute; the test fails if
# either fails.
set(_oracle "'${CPM_ESCRIPT_EXECUTABLE}' '${CMAKE_CURRENT_SOURCE_DIR}/cpm_oracle.escript' --asn-dir '${CPM_ERLANG_ASN1_DIR}' --work-dir '${CPM_ERLANG_WORK_DIR}'")
set(_script "rc=0")
if(_cpm_v1)
  string(APPEND _script "; ${_oracle} --version v1${_cpm_v1} || rc=1")
endif()
if(_cpm_v2)
  string(APPEND _script "; ${_oracle} --version v2 --cpm-containers-length without-extension-bit${_cpm_v2} || rc=1")
endif()
string(APPEND _script "; exit $rc")
add_test(NAME erlang_interop_vectors COMMAND "${CPM_SH_EXECUTABLE}" -c "${_script}")
set_tests_properties(erlang_interop_vectors PROPERTIES TIMEOUT 600 LABELS "erlang;interop")
