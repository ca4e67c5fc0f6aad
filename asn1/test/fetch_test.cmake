# The download path of cpm_etsi_modules_fetch, against a local file:// mirror:
#   cmake -DSRC=<repo> -DMIRROR_DIR=<folder with v1/ v2/> -DWORK=<scratch> -P fetch_test.cmake
# 1. a faithful mirror: every manifest file arrives with its sha256;
# 2. a mirror with one altered file: the fetch fails and names the file and sha256.
if(NOT MODE)
  set(MODE outer)
endif()
include(${SRC}/asn1/modules.cmake)
include(${SRC}/cmake/EtsiAsn1.cmake)
set(CPM_ETSI_ASN1_DIR "")

if(MODE STREQUAL "fetch")
  set(CPM_ETSI_ASN1_MIRROR "${MIRROR}")
  cpm_etsi_modules_fetch(OUT_DIR "${OUT}")
  return()
endif()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND ${CMAKE_COMMAND} -DSRC=${SRC} -DMODE=fetch -DMIRROR=file://${MIRROR_DIR} -DOUT=${WORK}/good
                        -P ${CMAKE_CURRENT_LIST_FILE}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fetch from a faithful mirror failed:\n${out}")
endif()
list(LENGTH CPM_ETSI_MODULES n)
file(GLOB_RECURSE got "${WORK}/good/*.asn")
list(LENGTH got m)
if(NOT n EQUAL m)
  message(FATAL_ERROR "expected ${n} module files, got ${m}")
endif()

file(COPY "${MIRROR_DIR}/v1" "${MIRROR_DIR}/v2" DESTINATION "${WORK}/bad")
file(CHMOD_RECURSE "${WORK}/bad" FILE_PERMISSIONS OWNER_READ OWNER_WRITE DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
file(APPEND "${WORK}/bad/v2/ETSI-ITS-CDD.asn" "-- altered\n")
execute_process(COMMAND ${CMAKE_COMMAND} -DSRC=${SRC} -DMODE=fetch -DMIRROR=file://${WORK}/bad -DOUT=${WORK}/bad-out
                        -P ${CMAKE_CURRENT_LIST_FILE}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc EQUAL 0)
  message(FATAL_ERROR "fetch accepted an altered module")
endif()
if(NOT out MATCHES "ETSI-ITS-CDD.asn" OR NOT out MATCHES "expected[ \n]+13d6893406459a7b")
  message(FATAL_ERROR "the failure does not name the file and its sha256:\n${out}")
endif()
if(EXISTS "${WORK}/bad-out/v2/ETSI-ITS-CDD.asn")
  message(FATAL_ERROR "the altered file was kept")
endif()
message(STATUS "fetch test: ${m} files fetched and verified; an altered file is refused")
