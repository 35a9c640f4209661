# flockxr-bench: Google Benchmark figures for the cores (run in Release; never a test).
add_executable(flockxr-bench
  scenes.cpp
  map_bench.cpp
  planner_bench.cpp
  team_bench.cpp
  mcap_bench.cpp)
target_link_libraries(flockxr-bench PRIVATE flockxr::map flockxr::planner flockxr::sim flockxr::team flockxr::mcap octomap
  benchmark::benchmark benchmark::benchmark_main flockxr::options)
add_subdirectory(load)
add_subdirectory(replay)
