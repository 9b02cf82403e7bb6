find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per source library, mirroring sim/, app/ and render/.
foreach(area sim app render)
  file(GLOB AREA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/test_*.cpp)
  if(AREA_TESTS)
    add_executable(test_${area} ${AREA_TESTS})
    target_link_libraries(test_${area} PRIVATE sawtooth_app GTest::gtest_main)
    target_compile_definitions(test_${area} PRIVATE
      SAWTOOTH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}" SAWTOOTH_BINARY="$<TARGET_FILE:sawtooth>")
    add_dependencies(test_${area} sawtooth)
    gtest_discover_tests(test_${area} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()

# sim/ must not depend on rendering, images, video or YAML (design card).
add_test(NAME sim_include_boundary
  COMMAND ${CMAKE_COMMAND} -DSIM_DIR=${CMAKE_SOURCE_DIR}/sim -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sim_includes.cmake)

# Sweeps on a real single-node Slurm (slurm-wlm, munge) and with GNU parallel (parallel): each skips,
# saying why, where its tools are missing or its daemons cannot start.
foreach(tool slurm parallel)
  string(SUBSTRING ${tool} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${tool} 1 -1 rest)
  add_test(NAME Cluster${first}${rest}.SweepResumesAfterAStoppedRun
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/test_${tool}_sweep.sh $<TARGET_FILE:sawtooth> ${CMAKE_SOURCE_DIR})
  set_tests_properties(Cluster${first}${rest}.SweepResumesAfterAStoppedRun PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
endforeach()
# The Slurm job of `export liggghts --slurm`: LIGGGHTS on two ranks in a real allocation, its dumps imported.
add_test(NAME ClusterSlurm.LiggghtsExportJobRunsOnTwoRanks
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/test_slurm_liggghts.sh $<TARGET_FILE:sawtooth> ${CMAKE_SOURCE_DIR})
set_tests_properties(ClusterSlurm.LiggghtsExportJobRunsOnTwoRanks PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 240)
