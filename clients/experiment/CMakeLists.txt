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

# Table II, the trace and the plots of a recorded session (flockxr-experiment --from-recording):
# the sample selection, the recording's reading and the analysis.
add_library(flockxr_experiment_recording sample_selection.cpp recorded_command.cpp wire_run_log.cpp session_recording.cpp
  from_recording.cpp)
target_include_directories(flockxr_experiment_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flockxr_experiment_recording PUBLIC flockxr_experiment_core flockxr::protocol flockxr::mcap
  flockxr::result PRIVATE flockxr_run_recorder flockxr::recording flockxr_wire_generated flockxr::options)
target_link_libraries(flockxr-experiment PRIVATE flockxr_experiment_recording)
