# generation (synthetic scenes) also feeds the conformance tests (integration/); the
# pipeline's stages only with CPM_BUILD_REFERENCE. What reads files a user gives is built always,
# so that the sanitizer build tests it: the scene, the Lanelet2 map (with the local frame of
# estimation, which also turns decoded CPMs into Gaussians) and the CAV scenario file.
add_subdirectory(generation)
add_subdirectory(scene)
add_subdirectory(estimation)
add_subdirectory(map)
add_subdirectory(scenario)
if(CPM_BUILD_TESTS)
  add_subdirectory(integration)
endif()
if(CPM_BUILD_REFERENCE)
  add_subdirectory(tracking)
  add_subdirectory(sensors)
  add_subdirectory(irsu)
  add_subdirectory(cav)
  add_subdirectory(planning)
  add_subdirectory(costmap)
  add_subdirectory(control)
endif()
