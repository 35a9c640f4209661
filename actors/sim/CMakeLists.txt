# Simulation core: true world geometry, a ray-cast depth sensor, drone dynamics and the
# scripted operator; the seeded scene family and the plan-following operator model. Shared by the benchmarks, the experiment, the server and the drone
# simulator.
flockxr_add_core(sim
  SOURCES core/world.cpp core/depth_sensor.cpp core/drone_dynamics.cpp core/scripted_operator.cpp
    core/clearance_grid.cpp core/route_field.cpp core/scene_family.cpp core/plan_following_operator.cpp)

# Scenario files (YAML, yaml-cpp): world, team, goal, operator script and every parameter; a
# scenario's own scene and its operator (the script, or the operator model without one).
find_package(yaml-cpp REQUIRED)
flockxr_add_core(scenario
  SOURCES scenario/scenario.cpp scenario/scenario_base.cpp scenario/drone_entry.cpp scenario/ros_names.cpp
    scenario/scenario_run.cpp
  DEPENDS flockxr::sim flockxr::map flockxr::planner flockxr::team flockxr::result)
target_link_libraries(flockxr_scenario PRIVATE yaml-cpp)
