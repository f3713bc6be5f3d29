include(GoogleTest)

# suturesim_test(NAME SOURCES... LIBS ... [PROPERTIES ...]): one GoogleTest executable registered
# with ctest, its tests given the ctest PROPERTIES.
function(suturesim_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${SUTURESIM_WARNINGS})
  gtest_discover_tests(${name} TEST_PREFIX "${name}." WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES ${T_PROPERTIES})
endfunction()

add_subdirectory(engine)
add_subdirectory(exercises)
add_subdirectory(app)

# The shipped knot trajectories regenerate byte for byte from tools/knot_trajectory.py.
add_test(NAME tools.knot_trajectory_regenerates
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/regenerate_trajectories.sh ${PROJECT_SOURCE_DIR})
