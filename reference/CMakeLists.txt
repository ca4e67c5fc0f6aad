# generation (synthetic scenes) also feeds the conformance tests (integration/); the
# pipeline's stages only with CPM_BUILD_REFERENCE. The scene is built always: its scenario
# parser reads files a user gives, so the sanitizer build tests it.
add_subdirectory(generation)
add_subdirectory(scene)
if(CPM_BUILD_TESTS)
  add_subdirectory(integration)
endif()
if(CPM_BUILD_REFERENCE)
  add_subdirectory(estimation)
  add_subdirectory(tracking)
  add_subdirectory(sensors)
  add_subdirectory(irsu)
  add_subdirectory(cav)
  add_subdirectory(map)
  add_subdirectory(planning)
endif()
