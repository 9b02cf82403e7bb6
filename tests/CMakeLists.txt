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
