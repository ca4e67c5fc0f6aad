# Helpers for asn1/CMakeLists.txt: fetch + verify the ETSI modules, patch them,
# run asn1c, and build one symbol-isolated object per CPM version.

# Copies (or downloads) every manifest file to OUT_DIR/<version>/<file> and
# checks its sha256. Fails with a message naming the file on any mismatch.
function(cpm_etsi_modules_fetch)
  cmake_parse_arguments(A "" "OUT_DIR" "" ${ARGN})
  foreach(entry IN LISTS CPM_ETSI_MODULES)
    string(REPLACE "|" ";" f "${entry}")
    list(GET f 0 ver)
    list(GET f 1 name)
    list(GET f 3 sha)
    list(GET f 4 url)
    set(dst "${A_OUT_DIR}/${ver}/${name}")
    if(CPM_ETSI_ASN1_DIR)
      set(src "${CPM_ETSI_ASN1_DIR}/${ver}/${name}")
      if(NOT EXISTS "${src}")
        message(FATAL_ERROR "CPM_ETSI_ASN1_DIR=${CPM_ETSI_ASN1_DIR} has no ${ver}/${name}. "
                            "Point it at a folder with the official modules (see README), "
                            "or set it empty to download the pinned files.")
      endif()
      file(SHA256 "${src}" got)
      if(NOT got STREQUAL sha)
        message(FATAL_ERROR "${src}: sha256 ${got}, expected ${sha} (asn1/modules.cmake). "
                            "The project's patches are made for exactly that file.")
      endif()
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${src}")
      configure_file("${src}" "${dst}" COPYONLY)
    else()
      if(EXISTS "${dst}")
        file(SHA256 "${dst}" got)
        if(got STREQUAL sha)
          continue()
        endif()
      endif()
      if(CPM_ETSI_ASN1_MIRROR)
        set(url "${CPM_ETSI_ASN1_MIRROR}/${ver}/${name}")
      endif()
      message(STATUS "Downloading ${ver}/${name} from ${url}")
      file(DOWNLOAD "${url}" "${dst}.part" STATUS st TLS_VERIFY ON)
      list(GET st 0 rc)
      if(NOT rc EQUAL 0)
        file(REMOVE "${dst}.part")
        list(GET st 1 msg)
        message(FATAL_ERROR "Download of ${ver}/${name} from ${url} failed: ${msg}. "
                            "Set CPM_ETSI_ASN1_DIR to a local copy of the modules (see README).")
      endif()
      file(SHA256 "${dst}.part" got)
      if(NOT got STREQUAL sha)
        file(REMOVE "${dst}.part")
        message(FATAL_ERROR "${url}: sha256 ${got}, expected ${sha} (asn1/modules.cmake)")
      endif()
      file(RENAME "${dst}.part" "${dst}")
    endif()
  endforeach()
endfunction()

# The stamp of one module set's generated code: asn1c, the sha256 of every module
# file and of the patch. OUT: the stamp; FILES_OUT: the set's "folder/file" entries.
function(cpm_asn1c_stamp v patch out files_out)
  set(files "")
  set(stamp_in "asn1c=${ASN1C_EXECUTABLE}")
  foreach(rel IN LISTS CPM_ASN1C_FILES_${v})
    set(sha "")
    foreach(entry IN LISTS CPM_ETSI_MODULES)
      string(REPLACE "|" ";" f "${entry}")
      list(GET f 0 ver)
      list(GET f 1 name)
      if("${ver}/${name}" STREQUAL rel)
        list(GET f 3 sha)
      endif()
    endforeach()
    if(NOT sha)
      message(FATAL_ERROR "CPM_ASN1C_FILES_${v}: ${rel} is not in the manifest (asn1/modules.cmake)")
    endif()
    list(APPEND files "${rel}")
    string(APPEND stamp_in ";${rel}=${sha}")
  endforeach()
  file(SHA256 "${patch}" patch_sha)
  string(APPEND stamp_in ";patch=${patch_sha}")
  string(SHA256 stamp "${stamp_in}")

  set(${out} "${stamp}" PARENT_SCOPE)
  set(${files_out} "${files}" PARENT_SCOPE)
endfunction()

# Patches one module set (CPM_ASN1C_FILES_<set>: "folder/file" entries of the
# manifest, read from MODULE_DIR), runs asn1c on them and defines
#   cpm_asn1c_<set>_obj  OBJECT library of the generated C (internal use: modelgen)
#   cpm_asn1c_<set>      STATIC library: same code as one object with every
#                        symbol but the shim's localized (links beside the other sets)
# and sets CPM_ASN1C_<set>_GEN_DIR / CPM_ASN1C_<set>_PATCHED_FILES in the parent scope.
# Line ends are made LF before patching (CDD V2.4.1 is published with CRLF);
# asn1c and the patch see the same text either way.
function(cpm_asn1c_generate)
  cmake_parse_arguments(A "" "VERSION;MODULE_DIR;PATCH" "" ${ARGN})
  set(v ${A_VERSION})
  set(patched "${CMAKE_CURRENT_BINARY_DIR}/patched/${v}")
  set(gen "${CMAKE_CURRENT_BINARY_DIR}/gen/${v}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${A_PATCH}")

  cpm_asn1c_stamp(${v} "${A_PATCH}" stamp files)

  set(stamp_file "${gen}/.cpm-stamp")
  set(old_stamp "")
  if(EXISTS "${stamp_file}")
    file(READ "${stamp_file}" old_stamp)
  endif()
  if(NOT old_stamp STREQUAL stamp)
    file(REMOVE_RECURSE "${patched}" "${gen}")
    file(MAKE_DIRECTORY "${patched}" "${gen}")
    foreach(rel IN LISTS files)
      get_filename_component(name "${rel}" NAME)
      file(READ "${A_MODULE_DIR}/${rel}" text)
      string(REPLACE "\r\n" "\n" text "${text}")
      file(WRITE "${patched}/${name}" "${text}")
    endforeach()
    execute_process(COMMAND ${PATCH_EXECUTABLE} --batch --silent -p1 -d "${patched}"
                    INPUT_FILE "${A_PATCH}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "Applying ${A_PATCH} failed:\n${out}")
    endif()
    set(asn_files "")
    foreach(rel IN LISTS files)
      get_filename_component(name "${rel}" NAME)
      list(APPEND asn_files "${patched}/${name}")
    endforeach()
    execute_process(COMMAND ${ASN1C_EXECUTABLE} -fcompound-names -gen-PER -fincludes-quoted -pdu=all ${asn_files}
                    WORKING_DIRECTORY "${gen}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "asn1c failed on the patched ${v} modules:\n${out}")
    endif()
    # asn1c 0.9.28 always writes an example program; it is not part of the codec.
    file(REMOVE "${gen}/converter-sample.c" "${gen}/Makefile.am.sample")
    # -pdu=all also lists parameterized types (RegionalExtension), which have
    # no descriptor of their own: drop every entry without a generated file.
    file(READ "${gen}/pdu_collection.c" pdus)
    string(REGEX MATCHALL "struct asn_TYPE_descriptor_s asn_DEF_[A-Za-z0-9_]+" decls "${pdus}")
    foreach(d IN LISTS decls)
      string(REGEX REPLACE "^.*asn_DEF_" "" t "${d}")
      set(defined FALSE)
      if(EXISTS "${gen}/${t}.c")
        file(STRINGS "${gen}/${t}.c" hit REGEX "^asn_TYPE_descriptor_t asn_DEF_${t} = ")
        if(hit)
          set(defined TRUE)
        endif()
      endif()
      if(NOT defined)
        string(REPLACE "extern struct asn_TYPE_descriptor_s asn_DEF_${t};" "" pdus "${pdus}")
        string(REPLACE "&asn_DEF_${t}," "" pdus "${pdus}")
      endif()
    endforeach()
    file(WRITE "${gen}/pdu_collection.c" "${pdus}")
    file(WRITE "${stamp_file}" "${stamp}")
    message(STATUS "asn1c generated the ${v} code in ${gen}")
  endif()

  file(GLOB srcs "${gen}/*.c")
  add_library(cpm_asn1c_${v}_obj OBJECT ${srcs} ${PROJECT_SOURCE_DIR}/asn1/shim/asn1c_shim.c)
  target_include_directories(cpm_asn1c_${v}_obj PUBLIC "${gen}" PRIVATE ${PROJECT_SOURCE_DIR}/asn1/shim)
  target_compile_definitions(cpm_asn1c_${v}_obj PRIVATE CPM_SHIM_PREFIX=cpm_asn1c_${v}_)
  # Generated code is not ours to lint; hidden visibility lets objcopy localize it.
  # -g0: nobody debugs it here, and its ~1000 files compile faster without.
  target_compile_options(cpm_asn1c_${v}_obj PRIVATE -w -fvisibility=hidden -g0)
  if(CPM_SANITIZE OR CPM_FUZZ)
    # It is the test oracle and modelgen's input, not the code under test: not instrumented.
    # (asn1c 0.9.28's runtime also shifts signed values, per_support.c `buf[0] << 24` on an
    # int, INTEGER.c `(-1) << 8`, vlm/asn1c#489: defined by GCC, reported by UBSan.)
    target_compile_options(cpm_asn1c_${v}_obj PRIVATE -fno-sanitize=all)
  endif()
  set_target_properties(cpm_asn1c_${v}_obj PROPERTIES POSITION_INDEPENDENT_CODE ON)

  set(combined "${CMAKE_CURRENT_BINARY_DIR}/cpm_asn1c_${v}_isolated.o")
  add_custom_command(OUTPUT "${combined}"
    COMMAND ${CMAKE_LINKER} -r -o "${combined}" "$<TARGET_OBJECTS:cpm_asn1c_${v}_obj>"
    COMMAND ${CMAKE_OBJCOPY} --localize-hidden "${combined}"
    DEPENDS cpm_asn1c_${v}_obj $<TARGET_OBJECTS:cpm_asn1c_${v}_obj>
    COMMAND_EXPAND_LISTS VERBATIM
    COMMENT "Isolating the asn1c ${v} symbols")
  set_source_files_properties("${combined}" PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)
  add_library(cpm_asn1c_${v} STATIC "${combined}")
  set_target_properties(cpm_asn1c_${v} PROPERTIES LINKER_LANGUAGE C)
  target_include_directories(cpm_asn1c_${v} INTERFACE ${PROJECT_SOURCE_DIR}/asn1/shim)

  set(CPM_ASN1C_${v}_GEN_DIR "${gen}" PARENT_SCOPE)
  set(pf "")
  foreach(rel IN LISTS files)
    get_filename_component(name "${rel}" NAME)
    list(APPEND pf "${patched}/${name}")
  endforeach()
  set(CPM_ASN1C_${v}_PATCHED_FILES "${pf}" PARENT_SCOPE)
endfunction()

# CPM_ASN1_REUSE_BUILD: instead of generating, use another build tree's products
# (made from the same sources, checked here): its symbol-isolated cpm_asn1c_<set>
# libraries and its generated model, with empty cpm_model_<v> targets.
function(cpm_asn1c_reuse)
  cmake_parse_arguments(A "" "BUILD_DIR;PATCH_DIR" "" ${ARGN})
  set(r "${A_BUILD_DIR}")
  if(NOT EXISTS "${r}/CMakeCache.txt")
    message(FATAL_ERROR "CPM_ASN1_REUSE_BUILD: ${r} is not a build tree (no CMakeCache.txt)")
  endif()
  file(STRINGS "${r}/CMakeCache.txt" home REGEX "^CMAKE_HOME_DIRECTORY:INTERNAL=")
  string(REPLACE "CMAKE_HOME_DIRECTORY:INTERNAL=" "" home "${home}")
  if(NOT home STREQUAL PROJECT_SOURCE_DIR)
    # Another checkout of the same repository (a git worktree) may share the products when
    # asn1/ (modules manifest, patches, modelgen; its Markdown aside) is the same in both
    # commits and neither has local changes there.
    set(same_asn1 FALSE)
    find_package(Git QUIET)
    if(GIT_FOUND)
      set(code asn1 ":(exclude)asn1/*.md")
      execute_process(COMMAND ${GIT_EXECUTABLE} -C "${home}" rev-parse HEAD OUTPUT_VARIABLE theirs
                      OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc1 ERROR_QUIET)
      execute_process(COMMAND ${GIT_EXECUTABLE} -C "${PROJECT_SOURCE_DIR}" diff --quiet "${theirs}" HEAD -- ${code}
                      RESULT_VARIABLE rc2 ERROR_QUIET)
      execute_process(COMMAND ${GIT_EXECUTABLE} -C "${home}" diff --quiet HEAD -- ${code} RESULT_VARIABLE rc3 ERROR_QUIET)
      execute_process(COMMAND ${GIT_EXECUTABLE} -C "${PROJECT_SOURCE_DIR}" diff --quiet HEAD -- ${code} RESULT_VARIABLE rc4
                      ERROR_QUIET)
      if(rc1 EQUAL 0 AND rc2 EQUAL 0 AND rc3 EQUAL 0 AND rc4 EQUAL 0)
        set(same_asn1 TRUE)
      endif()
    endif()
    if(NOT same_asn1)
      message(FATAL_ERROR "CPM_ASN1_REUSE_BUILD: ${r} was configured from ${home}, not from ${PROJECT_SOURCE_DIR}")
    endif()
  endif()
  foreach(v IN LISTS CPM_ASN1C_SETS)
    cpm_asn1c_stamp(${v} "${A_PATCH_DIR}/${v}-asn1c-0.9.28.patch" stamp files)
    set(old_stamp "")
    if(EXISTS "${r}/asn1/gen/${v}/.cpm-stamp")
      file(READ "${r}/asn1/gen/${v}/.cpm-stamp" old_stamp)
    endif()
    set(lib "${r}/asn1/libcpm_asn1c_${v}.a")
    if(NOT old_stamp STREQUAL stamp OR NOT EXISTS "${lib}")
      message(FATAL_ERROR "CPM_ASN1_REUSE_BUILD: ${r} has no up-to-date asn1c ${v} build (build it first)")
    endif()
    add_library(cpm_asn1c_${v} STATIC IMPORTED GLOBAL)
    set_target_properties(cpm_asn1c_${v} PROPERTIES IMPORTED_LOCATION "${lib}" IMPORTED_LINK_INTERFACE_LANGUAGES C
                          INTERFACE_INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}/asn1/shim")
  endforeach()
  foreach(v v1 v2)
    foreach(f model.hpp schema.hpp)
      if(NOT EXISTS "${r}/generated/include/cpm/${v}/${f}")
        message(FATAL_ERROR "CPM_ASN1_REUSE_BUILD: ${r} has no generated ${v}/${f} (build it first)")
      endif()
    endforeach()
    add_custom_target(cpm_model_${v})
  endforeach()
  set(CPM_GENERATED_INCLUDE "${r}/generated/include" CACHE INTERNAL "")
  message(STATUS "Reusing the asn1c libraries and the generated model of ${r}")
endfunction()
