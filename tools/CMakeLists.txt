add_library(switchopt_cli STATIC flags.cc trial_flags.cc trial_outputs.cc cmd_fk.cc cmd_scenes.cc cmd_trial.cc cmd_grasps.cc
  cmd_render.cc cmd_bench.cc cmd_report.cc bench_report.cc bench_runner.cc bench_trials.cc results_file.cc)
target_include_directories(switchopt_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(switchopt_cli PUBLIC switchopt_planner switchopt_render switchopt_grasp switchopt_sim nlohmann_json::nlohmann_json)

add_executable(switchopt main.cc)
target_link_libraries(switchopt PRIVATE switchopt_cli)
# The binary lands at build/switchopt.
set_target_properties(switchopt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
