# generation (synthetic scenes) also feeds the conformance tests (integration/); the
# pipeline's stages only with CPM_BUILD_REFERENCE.
add_subdirectory(generation)
if(CPM_BUILD_TESTS)
  add_subdirectory(integration)
endif()
if(CPM_BUILD_REFERENCE)
  add_subdirectory(estimation)
  add_subdirectory(tracking)
endif()
