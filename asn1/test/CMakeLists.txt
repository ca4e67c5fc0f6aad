get_filename_component(_mirror "${PROJECT_SOURCE_DIR}/../shared/etsi-asn1" ABSOLUTE)
if(CPM_ETSI_ASN1_DIR)
  set(_mirror "${CPM_ETSI_ASN1_DIR}")
endif()
add_test(NAME asn1_fetch_pinned_modules
         COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DMIRROR_DIR=${_mirror}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fetch-test -P ${CMAKE_CURRENT_SOURCE_DIR}/fetch_test.cmake)

# The extensible-SIZE check must notice a SIZE that asn1c made non-extensible:
# VehicleSensorPropertyList is SIZE(1..10) in the generated code.
add_test(NAME asn1_size_check_detects_a_lost_extension
         COMMAND sh -c "printf 'VehicleSensorPropertyList ::= SEQUENCE (SIZE(1..10, ...)) OF VehicleSensorProperties\\n' > lost.asn && ! \"$0\" --check-sizes lost.asn"
                 $<TARGET_FILE:cpm-modelgen-v1>
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(asn1_size_check_detects_a_lost_extension PROPERTIES
  PASS_REGULAR_EXPRESSION "VehicleSensorPropertyList has an extensible SIZE in the module but not in the generated code")
