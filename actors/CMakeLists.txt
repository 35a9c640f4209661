add_subdirectory(map)
add_subdirectory(planner)
add_subdirectory(sim)
