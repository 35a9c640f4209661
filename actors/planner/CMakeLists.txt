# Planner core: the user-in-the-loop LQMT motion-primitive A* (paper eq. 1-2).
add_library(flockxr_planner
  core/primitive.cpp
  core/trajectory.cpp
  core/cost_terms.cpp
  core/heuristic.cpp
  core/reachable_space.cpp
  core/planner.cpp)
add_library(flockxr::planner ALIAS flockxr_planner)
target_include_directories(flockxr_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(flockxr_planner PUBLIC Eigen3::Eigen flockxr::map PRIVATE flockxr::options)
