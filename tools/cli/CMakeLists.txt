# The commit the binary is built from, refreshed at every build (tools/cli/code_version.h).
set(SWITCHOPT_CODE_VERSION_CC ${CMAKE_CURRENT_BINARY_DIR}/code_version.cc)
add_custom_target(switchopt_code_version_file
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${SWITCHOPT_CODE_VERSION_CC}
          -P ${PROJECT_SOURCE_DIR}/cmake/code_version.cmake
  BYPRODUCTS ${SWITCHOPT_CODE_VERSION_CC}
  COMMENT "Recording the git commit of the build")
add_library(switchopt_code_version STATIC ${SWITCHOPT_CODE_VERSION_CC})
target_include_directories(switchopt_code_version PUBLIC ${PROJECT_SOURCE_DIR})
add_dependencies(switchopt_code_version switchopt_code_version_file)

add_library(switchopt_cli STATIC flags.cc output_dir.cc experiment_id.cc folder_lock.cc trial_flags.cc tuning_flag_table.cc shell_quote.cc trial_outputs.cc cmd_fk.cc cmd_scenes.cc cmd_trial.cc cmd_grasps.cc
  cmd_render.cc cmd_import_grasps.cc cmd_bench.cc bench_inputs.cc cmd_report.cc bench_report.cc time_split.cc bench_runner.cc grasp_set_cache.cc bench_trials.cc results_file.cc benchmark_db.cc)
target_include_directories(switchopt_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(switchopt_cli PUBLIC switchopt_code_version switchopt_planner switchopt_render switchopt_grasp switchopt_sim nlohmann_json::nlohmann_json SQLite::SQLite3)

# `switchopt sequence` and its report (SceneReplica's pick-and-place protocol).
target_sources(switchopt_cli PRIVATE cmd_sequence.cc sequence_attempt.cc sequence_orders.cc sequence_report.cc sequence_render.cc sequence_replay.cc sequence_runner.cc)

add_executable(switchopt main.cc)
target_link_libraries(switchopt PRIVATE switchopt_cli)
# The binary lands at build/switchopt.
set_target_properties(switchopt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# scenes --generate: the layout generator, its object library and acceptance rule.
target_sources(switchopt_cli PRIVATE object_library.cc layout_generator.cc layout_acceptance.cc)
