# cpm-modelgen runs once per CPM version over that version's asn1c descriptors
# and writes the C++ model + schema headers into the build tree.
set(CPM_GENERATED_INCLUDE "${CMAKE_BINARY_DIR}/generated/include" CACHE INTERNAL "")

set(_args_v1 --root CPM)
set(_args_v2 --root CollectivePerceptionMessage
    --open-type "WrappedCpmContainer.containerData=containerId:1=OriginatingVehicleContainer,2=OriginatingRsuContainer,3=SensorInformationContainer,4=PerceptionRegionContainer,5=PerceivedObjectContainer"
    --interop-size WrappedCpmContainers)

foreach(v v1 v2)
  add_executable(cpm-modelgen-${v} modelgen.cpp $<TARGET_OBJECTS:cpm_asn1c_${v}_obj>)
  target_include_directories(cpm-modelgen-${v} PRIVATE ${CPM_ASN1C_${v}_GEN_DIR})
  # The generator only reads descriptors; sanitizers would only slow the build.
  target_compile_options(cpm-modelgen-${v} PRIVATE -w)
  set(out "${CPM_GENERATED_INCLUDE}/cpm/${v}")
  set(check_args "")
  foreach(f IN LISTS CPM_ASN1C_${v}_PATCHED_FILES)
    list(APPEND check_args --check-sizes "${f}")
  endforeach()
  add_custom_command(
    OUTPUT "${out}/model.hpp" "${out}/schema.hpp"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${out}"
    COMMAND cpm-modelgen-${v} ${check_args} --namespace cpm::${v} ${_args_${v}}
            --model "${out}/model.hpp" --model-include "cpm/${v}/model.hpp" --schema "${out}/schema.hpp"
    DEPENDS cpm-modelgen-${v}
    COMMENT "Generating the C++ model of CPM ${v} (and checking extensible SIZE constraints)"
    VERBATIM)
  add_custom_target(cpm_model_${v} DEPENDS "${out}/model.hpp" "${out}/schema.hpp")
endforeach()
