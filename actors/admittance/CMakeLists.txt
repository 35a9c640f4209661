# Admittance core: the variable admittance controller (eq. 4), its path reference p_r, the
# user force and the obstacle repulsion (eq. 3).
add_library(flockxr_admittance
  core/admittance_controller.cpp
  core/path_reference.cpp
  core/repulsion.cpp)
add_library(flockxr::admittance ALIAS flockxr_admittance)
target_include_directories(flockxr_admittance PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(flockxr_admittance PUBLIC Eigen3::Eigen flockxr::planner PRIVATE flockxr::options)
