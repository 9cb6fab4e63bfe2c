add_library(switchopt_sim STATIC mujoco_errors.cc mjcf_builder.cc world.cc scene_checks.cc kinematics.cc chain_kinematics.cc collision_query.cc query_pairs.cc primitive_distance.cc trajectory_timing.cc physics_session.cc executor.cc pose_ik.cc)
target_include_directories(switchopt_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(switchopt_sim PUBLIC switchopt_models mujoco::mujoco Eigen3::Eigen)
