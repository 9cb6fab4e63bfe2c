# switchopt_grasp: grasp candidates and their holdability, grasp-set files and imports, grasp IK and the
# per-trial IK cache.
add_library(switchopt_grasp STATIC
  grasp.cc gripper_model.cc scene_solids.cc grasp_generator.cc grasp_io.cc grasp_file.cc grasp_import.cc grasp_ik.cc
  ik_cache.cc)
target_include_directories(switchopt_grasp PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(switchopt_grasp PUBLIC switchopt_sim nlohmann_json::nlohmann_json Threads::Threads)
