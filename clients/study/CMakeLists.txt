# flockxr-study: the paper's claim on a seeded family of scenes, and the sensitivity table.
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
add_library(flockxr_study_core study_scenario.cpp paired_stats.cpp study_runner.cpp study_report.cpp sensitivity.cpp)
target_include_directories(flockxr_study_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flockxr_study_core PUBLIC flockxr_experiment_core flockxr::sim flockxr::scenario Threads::Threads
  PRIVATE flockxr::svg_plot flockxr::options)

add_executable(flockxr-study main.cpp)
target_compile_definitions(flockxr-study PRIVATE
  FLOCKXR_DEFAULT_SCENARIO="${PROJECT_SOURCE_DIR}/deploy/scenarios/paper.yaml")
target_link_libraries(flockxr-study PRIVATE flockxr_study_core CLI11::CLI11 flockxr::options)
