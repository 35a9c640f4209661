# Simulation core: true world geometry and a ray-cast depth sensor (later: drone dynamics,
# scenarios). Shared by the benchmarks, the experiment, the server and the drone simulator.
add_library(flockxr_sim
  core/world.cpp
  core/depth_sensor.cpp
  core/drone_dynamics.cpp
  core/scripted_operator.cpp)
add_library(flockxr::sim ALIAS flockxr_sim)
target_include_directories(flockxr_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(flockxr_sim PUBLIC Eigen3::Eigen PRIVATE flockxr::options)

# Scenario files (YAML, yaml-cpp): world, team, goal, operator script and every parameter.
find_package(yaml-cpp REQUIRED)
add_library(flockxr_scenario scenario/scenario.cpp)
add_library(flockxr::scenario ALIAS flockxr_scenario)
target_link_libraries(flockxr_scenario PUBLIC flockxr::sim flockxr::map flockxr::planner flockxr::team
  PRIVATE yaml-cpp flockxr::options)
