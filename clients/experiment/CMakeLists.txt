# flockxr-experiment: the paper's experiment, closed loop in simulation.
find_package(CLI11 REQUIRED)
add_library(flockxr_experiment_core mission.cpp metrics.cpp report.cpp)
target_include_directories(flockxr_experiment_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flockxr_experiment_core PUBLIC flockxr::scenario flockxr::team flockxr::planner flockxr::map
  flockxr::sim flockxr::svg_plot PRIVATE flockxr::options)

add_executable(flockxr-experiment main.cpp)
target_compile_definitions(flockxr-experiment PRIVATE
  FLOCKXR_DEFAULT_SCENARIO="${PROJECT_SOURCE_DIR}/deploy/scenarios/paper.yaml")
target_link_libraries(flockxr-experiment PRIVATE flockxr_experiment_core CLI11::CLI11 flockxr::options)
