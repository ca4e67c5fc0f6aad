# Code generation from the official ETSI modules.
#   1. find the modules (CPM_ETSI_ASN1_DIR) or download the pinned files;
#   2. check every file's sha256 against modules.cmake;
#   3. apply the project's patches (patches/*.patch, see ASN1C-NOTES points 1-6);
#   4. run asn1c once per module set: v1, v2 (CDD 3.1) and v2cdd4 (CDD 4.x) (configure
#      time; reruns when inputs change);
#   5. compile each generated set into one object whose runtime symbols are
#      localized, so v1 and v2 link into one binary (ASN1C-NOTES point 8);
#   6. run cpm-modelgen over asn1c's type descriptors to emit the C++ model.
include(${CMAKE_CURRENT_SOURCE_DIR}/modules.cmake)
include(${PROJECT_SOURCE_DIR}/cmake/EtsiAsn1.cmake)

find_program(ASN1C_EXECUTABLE asn1c REQUIRED)
find_program(PATCH_EXECUTABLE patch REQUIRED)

set(_default_dir "${PROJECT_SOURCE_DIR}/../shared/etsi-asn1")
if(EXISTS "${_default_dir}/v1" AND EXISTS "${_default_dir}/v2")
  get_filename_component(_default_dir "${_default_dir}" ABSOLUTE)
else()
  set(_default_dir "")
endif()
set(CPM_ETSI_ASN1_DIR "${_default_dir}" CACHE PATH
    "Folder with the official ETSI modules (v1/, v2/, cdd-v2.2.1/, cdd-v2.4.1/); empty: download the pinned files")
set(CPM_ETSI_ASN1_MIRROR "" CACHE STRING
    "Base URL with v1/ and v2/ holding the module files, used instead of the pinned URLs when downloading")

cpm_etsi_modules_fetch(OUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/etsi)

set(CPM_ASN1_REUSE_BUILD "" CACHE PATH
    "A build tree of these sources whose asn1c libraries and generated model this build uses instead of making its own (CI: the sanitizer and fuzz builds reuse the first build's)")
if(CPM_ASN1_REUSE_BUILD)
  get_filename_component(_reuse "${CPM_ASN1_REUSE_BUILD}" ABSOLUTE)
  cpm_asn1c_reuse(BUILD_DIR "${_reuse}" PATCH_DIR ${CMAKE_CURRENT_SOURCE_DIR}/patches)
  return()  # (asn1/test checks the generation, which that build ran)
endif()

foreach(v IN LISTS CPM_ASN1C_SETS)
  cpm_asn1c_generate(VERSION ${v} MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR}/etsi
                     PATCH ${CMAKE_CURRENT_SOURCE_DIR}/patches/${v}-asn1c-0.9.28.patch)
endforeach()

add_subdirectory(modelgen)

if(CPM_BUILD_TESTS)
  add_subdirectory(test)
endif()
