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
switchopt_test(executor_test executor_test.cc)

set(SWITCHOPT_TEST_LIBS switchopt_render)
switchopt_test(render_test render_test.cc)
switchopt_test(trial_figures_test trial_figures_test.cc)

set(SWITCHOPT_TEST_LIBS mujoco::mujoco)
switchopt_test(scenes_test scenes_test.cc)

set(SWITCHOPT_TEST_LIBS switchopt_planner)
switchopt_test(sqp_solver_test sqp_solver_test.cc)

# --- grasp candidates, grasp files, grasp IK (issue 3).
set(SWITCHOPT_TEST_LIBS switchopt_grasp)
switchopt_test(grasp_test grasp_test.cc)
switchopt_test(ik_test ik_test.cc)
add_dependencies(grasp_test switchopt)  # the CLI tests run the binary
target_compile_definitions(grasp_test PRIVATE SWITCHOPT_BINARY="$<TARGET_FILE:switchopt>")
find_package(benchmark CONFIG REQUIRED)
add_executable(grasp_bench bench/grasp_bench.cc)
target_link_libraries(grasp_bench PRIVATE switchopt_grasp benchmark::benchmark_main)

set(SWITCHOPT_TEST_LIBS switchopt_planner)
switchopt_test(switchopt_test switchopt_test.cc)

add_executable(cli_test cli_test.cc)
target_link_libraries(cli_test PRIVATE GTest::gtest_main)
target_compile_definitions(cli_test PRIVATE SWITCHOPT_BINARY="$<TARGET_FILE:switchopt>")
add_dependencies(cli_test switchopt)
gtest_discover_tests(cli_test)

# --- benchmark harness: bench, report (issue: Table I / Fig. 2).
set(SWITCHOPT_TEST_LIBS switchopt_cli)
switchopt_test(bench_test bench_test.cc)
add_dependencies(bench_test switchopt)  # the CLI tests run the binary
target_compile_definitions(bench_test PRIVATE SWITCHOPT_BINARY="$<TARGET_FILE:switchopt>")

# --- benchmarks (Google Benchmark): they report what they measure; run by hand, not by ctest.
add_executable(sim_bench bench/sim_bench.cc)
target_link_libraries(sim_bench PRIVATE switchopt_sim benchmark::benchmark_main)
add_executable(planner_bench bench/planner_bench.cc)
target_link_libraries(planner_bench PRIVATE switchopt_planner benchmark::benchmark_main)
