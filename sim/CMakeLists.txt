# switchopt_sim: MuJoCo worlds of the robot and a scene, kinematics and the one pose IK, collision queries, the
# exact convex primitives, trajectory timing and execution in physics, and the worker pool parallel loops run on.
add_library(switchopt_sim STATIC
  mujoco_errors.cc mjcf_builder.cc world.cc scene_checks.cc xml_scan.cc kinematics.cc chain_kinematics.cc pose_ik.cc collision_query.cc
  query_pairs.cc body_pair_groups.cc convex_solid.cc box_overlap.cc geom_solid.cc primitive_distance.cc line_interval.cc prism_extent.cc worker_pool.cc
  trajectory_timing.cc physics_session.cc grasp_run.cc executor.cc pick_and_place.cc settled_scene.cc)
target_include_directories(switchopt_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(switchopt_sim PUBLIC switchopt_models mujoco::mujoco Eigen3::Eigen)
# TinyXml (libtinyxml-dev, which liburdfdom-dev depends on): settled_scene.cc rewrites scene files.
find_path(TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)
target_include_directories(switchopt_sim PRIVATE ${TINYXML_INCLUDE_DIR})
target_link_libraries(switchopt_sim PRIVATE ${TINYXML_LIBRARY})
