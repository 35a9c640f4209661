# flockxr-dronesim: simulated drones over the DDS drone link (the sim core and scenario files).
find_package(CLI11 REQUIRED)
add_executable(flockxr-dronesim main.cpp fleet.cpp px4_vehicle.cpp)
target_link_libraries(flockxr-dronesim PRIVATE flockxr::dds flockxr::sim flockxr::scenario CLI11::CLI11 flockxr::log
  flockxr::options)
