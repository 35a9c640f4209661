# flockxr-load: fan-out and latency of the server with headless clients on loopback.
find_package(CLI11 REQUIRED)
add_executable(flockxr-load load_bench.cpp)
target_compile_definitions(flockxr-load PRIVATE
  FLOCKXR_DEFAULT_SCENARIO="${PROJECT_SOURCE_DIR}/deploy/scenarios/paper.yaml")
target_link_libraries(flockxr-load PRIVATE flockxr_embedded flockxr::recording flockxr::mcap flockxr_net flockxr_ws_client flockxr_wire_generated
  CLI11::CLI11 flockxr::options)

# flockxr-load-clients: spectators in processes of their own against a running server
# (bench/load/fanout.sh starts one and runs it).
add_executable(flockxr-load-clients load_clients.cpp)
target_link_libraries(flockxr-load-clients PRIVATE flockxr::protocol flockxr_ws_client flockxr_wire_generated CLI11::CLI11
  flockxr::options)
