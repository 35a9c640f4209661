add_executable(flockxr-plan-demo main.cpp)
target_link_libraries(flockxr-plan-demo PRIVATE flockxr::planner flockxr::sim flockxr::options)
