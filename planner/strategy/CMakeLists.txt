# switchopt_planner: trials (one arm, both arms), the strategies (Single-Goal, Multi-Goal, SwitchOpt and its
# ablations, the OMPL peers), the candidate evaluator, path checks and metrics, result records.
add_library(switchopt_planner STATIC
  trial_options.cc trial_result_json.cc trial_context.cc path_check.cc path_metrics.cc strategy_baselines.cc
  switchopt_rules.cc candidate_evaluator.cc switchopt_strategy.cc trial.cc arm_trial.cc
  clearance_checker.cc path_resample.cc ompl_seeded.cc ompl_space.cc transit_planner.cc ompl_strategy.cc)
target_include_directories(switchopt_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(switchopt_planner SYSTEM PUBLIC ${SWITCHOPT_OMPL_INCLUDE_DIRS})
target_link_libraries(switchopt_planner PUBLIC switchopt_trajopt switchopt_grasp nlohmann_json::nlohmann_json
  Threads::Threads ${OMPL_LIBRARIES})
