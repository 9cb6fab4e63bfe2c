# --- switchopt_grasp: grasp candidates, grasp-set files, grasp IK and the per-trial IK cache (issue 3).
add_library(switchopt_grasp STATIC
  grasp.cc gripper_model.cc scene_solids.cc grasp_generator.cc grasp_io.cc grasp_file.cc grasp_import.cc ik.cc
  ik_cache.cc)
target_include_directories(switchopt_grasp PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(switchopt_grasp PUBLIC switchopt_sim nlohmann_json::nlohmann_json Threads::Threads)

# --- switchopt_optimizer: the trajectory problem (paper eqs. 1-7) and the step-by-step SQP on Ceres (issue 4).
add_library(switchopt_optimizer STATIC
  problem_options.cc trajectory.cc pose_residual.cc trajectory_evaluator.cc linearized_residuals.cc sqp_solver.cc)
target_include_directories(switchopt_optimizer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(switchopt_optimizer PUBLIC switchopt_sim Ceres::ceres)

# --- switchopt_planner: trials, the strategies (Single-Goal, Multi-Goal, SwitchOpt + ablations, the OMPL
# peers), path metrics, results.
add_library(switchopt_planner STATIC
  trial_options.cc trial_result_json.cc trial_context.cc path_check.cc path_metrics.cc strategy_baselines.cc
  switchopt_rules.cc candidate_evaluator.cc switchopt_strategy.cc trial.cc arm_trial.cc
  clearance_checker.cc path_resample.cc ompl_seeded.cc ompl_space.cc transit_planner.cc ompl_strategy.cc)
target_include_directories(switchopt_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(switchopt_planner SYSTEM PUBLIC ${SWITCHOPT_OMPL_INCLUDE_DIRS})
target_link_libraries(switchopt_planner PUBLIC switchopt_optimizer switchopt_grasp nlohmann_json::nlohmann_json
  Threads::Threads ${OMPL_LIBRARIES})
