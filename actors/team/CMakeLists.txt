# Team core: the paper's Olfati-Saber law (eq. 5-6) with a linear-time neighbour grid.
add_library(flockxr_team
  core/cohesion.cpp
  core/neighbor_grid.cpp
  core/team_controller.cpp
  core/control_loop.cpp)
add_library(flockxr::team ALIAS flockxr_team)
target_include_directories(flockxr_team PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(flockxr_team PUBLIC Eigen3::Eigen flockxr::admittance PRIVATE flockxr::options)
