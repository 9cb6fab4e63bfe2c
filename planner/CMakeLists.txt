# planner/: three libraries, each in its own folder, layered grasp, trajopt -> strategy.
add_subdirectory(grasp)    # switchopt_grasp
add_subdirectory(trajopt)  # switchopt_trajopt
add_subdirectory(strategy) # switchopt_planner
