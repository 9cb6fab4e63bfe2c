include(GoogleTest)

# The sanitizer build (SWITCHOPT_SANITIZE) tells the tests so: tests against a dense sampled reference draw
# fewer random cases there (tests/primitive_distance_test.cc says why), and the time-budgeted ABIT*'s answer is not
# judged there (tests/ompl_test.cc).
if(SWITCHOPT_SANITIZE)
  add_compile_definitions(SWITCHOPT_SANITIZER_BUILD=1)
endif()

# SWITCHOPT_TESTS_PER_BINARY=ON registers each test binary as one ctest test (all of its cases in one
# process) instead of one ctest test per case: CI's sanitizer pass uses it, where every process start (the
# instrumented MuJoCo model compile, the fixtures' Worlds) costs several times what it does in Release, and
# where no --gtest_list_tests discovery run per binary is needed at build time.
option(SWITCHOPT_TESTS_PER_BINARY "One ctest test per test binary instead of one per test case" OFF)

# Registers the cases of test binary `name` with ctest; ARGN: ctest properties (e.g. LABELS e2e).
function(switchopt_register_tests name)
  if(SWITCHOPT_TESTS_PER_BINARY)
    add_test(NAME ${name} COMMAND ${name})
    if(ARGN)
      set_tests_properties(${name} PROPERTIES ${ARGN})
    endif()
  elseif(ARGN)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${ARGN})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# One test binary per library; each links only what it tests. Tests that run the switchopt binary end to
# end carry the label "e2e" (the sanitizer build in .ci/run leaves them out).
function(switchopt_test name libs)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${libs} GTest::gtest_main)
  switchopt_register_tests(${name})
endfunction()

# SWITCHOPT_E2E_TESTS=OFF leaves the e2e tests out of the build (CI's sanitizer pass does not run them).
option(SWITCHOPT_E2E_TESTS "Build the end-to-end tests (label e2e)" ON)

function(switchopt_cli_test name libs)
  if(NOT SWITCHOPT_E2E_TESTS)
    return()
  endif()
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${libs} GTest::gtest_main)
  add_dependencies(${name} switchopt)
  target_compile_definitions(${name} PRIVATE SWITCHOPT_BINARY="$<TARGET_FILE:switchopt>")
  switchopt_register_tests(${name} LABELS e2e)
endfunction()

# models/, sim/, scenes/
switchopt_test(models_test switchopt_sim models_test.cc)
switchopt_test(kinematics_test switchopt_sim kinematics_test.cc)
switchopt_test(chain_kinematics_test switchopt_sim chain_kinematics_test.cc)
switchopt_test(collision_query_test switchopt_sim collision_query_test.cc)
switchopt_test(query_pairs_test switchopt_sim query_pairs_test.cc)
switchopt_test(body_pair_groups_test switchopt_sim body_pair_groups_test.cc)
switchopt_test(primitive_distance_test switchopt_sim primitive_distance_test.cc)
switchopt_test(executor_test switchopt_sim executor_test.cc)
switchopt_test(worker_pool_test switchopt_sim worker_pool_test.cc)
switchopt_test(scenes_test mujoco::mujoco scenes_test.cc)

# render/
switchopt_test(render_test switchopt_render render_test.cc)
switchopt_test(trial_figures_test switchopt_render trial_figures_test.cc)

# planner/: grasps and IK, the optimizer, SwitchOpt and trials
switchopt_test(ik_test switchopt_grasp ik_test.cc)
switchopt_test(sqp_solver_test switchopt_planner sqp_solver_test.cc)
switchopt_test(linearized_residuals_test switchopt_trajopt linearized_residuals_test.cc)
switchopt_test(affine_chain_test switchopt_trajopt affine_chain_test.cc)
switchopt_test(switchopt_test switchopt_planner switchopt_test.cc)
switchopt_test(switchopt_loop_test switchopt_planner switchopt_loop_test.cc)
switchopt_test(multi_goal_test switchopt_planner multi_goal_test.cc)
switchopt_test(candidate_scoring_test switchopt_planner candidate_scoring_test.cc)
switchopt_test(arm_trial_test switchopt_planner arm_trial_test.cc)
switchopt_test(trial_result_json_test switchopt_planner trial_result_json_test.cc)
# Plans and executes three grasps (~1 min): end to end like the CLI tests, so labelled e2e.
if(SWITCHOPT_E2E_TESTS)
  add_executable(grasp_families_test grasp_families_test.cc)
  target_link_libraries(grasp_families_test PRIVATE switchopt_planner GTest::gtest_main)
  switchopt_register_tests(grasp_families_test LABELS e2e)
endif()
switchopt_test(ompl_test switchopt_planner ompl_test.cc)
switchopt_cli_test(grasp_test switchopt_grasp grasp_test.cc)
switchopt_test(grasp_import_test switchopt_grasp grasp_import_test.cc)

# tools/: the command line, bench and report
switchopt_test(trial_flags_test switchopt_cli trial_flags_test.cc)
switchopt_test(grasp_set_cache_test switchopt_cli grasp_set_cache_test.cc)
switchopt_test(layout_generator_test switchopt_cli layout_generator_test.cc)
# The sequential protocol's orders, settled scenes, keys and report (fast); whole sequences run in
# sequence_cli_test (e2e).
switchopt_test(sequence_test switchopt_cli sequence_test.cc)
switchopt_cli_test(sequence_cli_test nlohmann_json::nlohmann_json sequence_cli_test.cc)
switchopt_cli_test(cli_test "" cli_test.cc)
switchopt_cli_test(bench_test switchopt_cli bench_test.cc)
switchopt_cli_test(bad_input_test "" bad_input_test.cc)
# Your own scene and grasp files, the Fetch grasp import and videos, through the binary (scene_file_test.cc).
switchopt_cli_test(scene_file_test nlohmann_json::nlohmann_json scene_file_test.cc)
if(SWITCHOPT_E2E_TESTS)
  target_include_directories(scene_file_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_include_directories(bad_input_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_include_directories(sequence_cli_test PRIVATE ${PROJECT_SOURCE_DIR})
endif()

# Fuzz: mutated input files through the binary (tests/fuzz/). Labelled "fuzz", not "e2e": the sanitizer
# pass of .ci/run runs it against its instrumented binary (a sanitizer report fails a case), with fewer
# cases because everything runs several times slower there.
if(SWITCHOPT_SANITIZE)
  set(SWITCHOPT_FUZZ_CASES 40)
else()
  set(SWITCHOPT_FUZZ_CASES 100)
endif()
add_executable(fuzz_test fuzz_test.cc)
target_link_libraries(fuzz_test PRIVATE switchopt_planner GTest::gtest_main)
add_dependencies(fuzz_test switchopt)
target_compile_definitions(fuzz_test PRIVATE SWITCHOPT_BINARY="$<TARGET_FILE:switchopt>"
                           FUZZ_CASES_PER_FILE=${SWITCHOPT_FUZZ_CASES})
switchopt_register_tests(fuzz_test LABELS fuzz TIMEOUT 900)

# One test per binary (the sanitizer pass): ctest -j2 starts the tests of highest COST first, so the longest
# binaries do not start late beside an idle core (on a clean clone there is no CTestCostData.txt and ctest
# would take them in the order above: switchopt_test, then the longest, started ~20th). The costs are
# seconds under the sanitizer (2026-12-17): CPU time of each binary alone for those the shared grasp sets
# changed, the wall time in .ci/run on a clean clone of 82487fc for the others; only their order matters,
# and ctest's own measurements replace them after a first run.
if(SWITCHOPT_TESTS_PER_BINARY)
  foreach(cost grasp_set_cache_test:74 switchopt_test:62 arm_trial_test:60 fuzz_test:47 multi_goal_test:39
               executor_test:24 ompl_test:11)
    string(REPLACE ":" ";" parts ${cost})
    list(GET parts 0 name)
    list(GET parts 1 seconds)
    set_tests_properties(${name} PROPERTIES COST ${seconds})
  endforeach()
endif()

# Benchmarks (Google Benchmark): they report what they measure; run by hand, never by ctest.
if(SWITCHOPT_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)
  foreach(bench sim_bench:switchopt_sim grasp_bench:switchopt_grasp planner_bench:switchopt_planner)
    string(REPLACE ":" ";" parts ${bench})
    list(GET parts 0 name)
    list(GET parts 1 lib)
    add_executable(${name} bench/${name}.cc)
    target_link_libraries(${name} PRIVATE ${lib} benchmark::benchmark_main)
  endforeach()
  # Context setup and 640x480 frame times (render_bench); execution real-time factor and filmstrip frame
  # time on scene 10 (trial_bench).
  foreach(name render_bench trial_bench)
    add_executable(${name} bench/${name}.cc)
    target_link_libraries(${name} PRIVATE switchopt_render benchmark::benchmark_main)
  endforeach()
  # Not a Google Benchmark: a longer fuzz run that prints its tally (tests/bench/fuzz_bench.cc).
  add_executable(fuzz_bench bench/fuzz_bench.cc)
  target_link_libraries(fuzz_bench PRIVATE switchopt_planner)
  add_dependencies(fuzz_bench switchopt)
  target_compile_definitions(fuzz_bench PRIVATE SWITCHOPT_BINARY="$<TARGET_FILE:switchopt>")
endif()
