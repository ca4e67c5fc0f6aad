# cpm-modelgen runs once per CPM version over that version's asn1c descriptors
# and writes the C++ model + schema headers into the build tree. For v2 it also
# runs over the CDD 4.x set (v2cdd4), whose schema digest the v2 run compares
# with its own: every wire difference of the 4.x dialect comes from the modules.
set(CPM_GENERATED_INCLUDE "${CMAKE_BINARY_DIR}/generated/include" CACHE INTERNAL "")

set(_args_v1 --root CPM)
set(_args_v2 --root CollectivePerceptionMessage
    --open-type "WrappedCpmContainer.containerData=containerId:1=OriginatingVehicleContainer,2=OriginatingRsuContainer,3=SensorInformationContainer,4=PerceptionRegionContainer,5=PerceivedObjectContainer"
    --interop-size WrappedCpmContainers)

foreach(v IN LISTS CPM_ASN1C_SETS)
  add_executable(cpm-modelgen-${v} modelgen.cpp $<TARGET_OBJECTS:cpm_asn1c_${v}_obj>)
  target_include_directories(cpm-modelgen-${v} PRIVATE ${CPM_ASN1C_${v}_GEN_DIR})
  # The generator only reads descriptors; sanitizers would only slow the build.
  target_compile_options(cpm-modelgen-${v} PRIVATE -w)
endforeach()

set(_digest "${CMAKE_CURRENT_BINARY_DIR}/v2cdd4.digest")
set(_check_v2cdd4 "")
foreach(f IN LISTS CPM_ASN1C_v2cdd4_PATCHED_FILES)
  list(APPEND _check_v2cdd4 --check-sizes "${f}")
endforeach()
add_custom_command(
  OUTPUT "${_digest}"
  COMMAND cpm-modelgen-v2cdd4 ${_check_v2cdd4} ${_args_v2} --digest "${_digest}"
  DEPENDS cpm-modelgen-v2cdd4
  COMMENT "Reading the CPM v2 schema of the CDD 4.x dialect (and checking its extensible SIZE constraints)"
  VERBATIM)
list(GET CPM_ASN1C_v2cdd4_PATCHED_FILES -1 _cdd4_module)
set(_extra_v2 --cdd4-digest "${_digest}" --cdd4-text "${_cdd4_module}")
set(_depends_v2 "${_digest}")

foreach(v v1 v2)
  set(out "${CPM_GENERATED_INCLUDE}/cpm/${v}")
  set(check_args "")
  foreach(f IN LISTS CPM_ASN1C_${v}_PATCHED_FILES)
    list(APPEND check_args --check-sizes "${f}")
  endforeach()
  add_custom_command(
    OUTPUT "${out}/model.hpp" "${out}/schema.hpp"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${out}"
    COMMAND cpm-modelgen-${v} ${check_args} --namespace cpm::${v} ${_args_${v}} ${_extra_${v}}
            --model "${out}/model.hpp" --model-include "cpm/${v}/model.hpp" --schema "${out}/schema.hpp"
    DEPENDS cpm-modelgen-${v} ${_depends_${v}}
    COMMENT "Generating the C++ model of CPM ${v} (and checking extensible SIZE constraints)"
    VERBATIM)
  add_custom_target(cpm_model_${v} DEPENDS "${out}/model.hpp" "${out}/schema.hpp")
endforeach()
