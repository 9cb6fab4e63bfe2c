include(GoogleTest)

# One test binary per library; each links only what it tests.
function(switchopt_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${SWITCHOPT_TEST_LIBS} GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

set(SWITCHOPT_TEST_LIBS switchopt_sim)
switchopt_test(models_test models_test.cc)
switchopt_test(kinematics_test kinematics_test.cc)
switchopt_test(collision_query_test collision_query_test.cc)

set(SWITCHOPT_TEST_LIBS switchopt_render)
switchopt_test(render_test render_test.cc)

set(SWITCHOPT_TEST_LIBS mujoco::mujoco)
switchopt_test(scenes_test scenes_test.cc)
