# switchopt_trajopt: the trajectory problem (paper eqs. 1-7) and the step-by-step SQP on Ceres. Knows nothing
# of grasp sets or switching: one target at a time.
add_library(switchopt_trajopt STATIC
  problem_options.cc trajectory.cc pose_residual.cc trajectory_evaluator.cc linearized_residuals.cc affine_chain.cc
  sqp_solver.cc)
target_include_directories(switchopt_trajopt PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(switchopt_trajopt PUBLIC switchopt_sim Ceres::ceres)
