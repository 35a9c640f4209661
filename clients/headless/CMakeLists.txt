# The headless client: a blocking WebSocket client of the protocol (Boost.Beast).
find_package(Boost 1.81 REQUIRED)
find_package(OpenSSL REQUIRED)
add_library(flockxr_ws_client ws_client.cpp)
target_include_directories(flockxr_ws_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flockxr_ws_client PUBLIC flockxr::protocol flockxr::result PRIVATE Boost::headers OpenSSL::SSL OpenSSL::Crypto
  flockxr::options)

find_package(CLI11 REQUIRED)
# The experiment's metrics from what a client sees (pure; unit-tested).
add_library(flockxr_run_recorder run_recorder.cpp)
target_include_directories(flockxr_run_recorder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flockxr_run_recorder PUBLIC flockxr_experiment_core PRIVATE flockxr::options)

# The client's parts without its socket (unit-tested): the command line, the member's state
# machine on decoded server frames, the CSV writers.
add_library(flockxr_headless_member client_options.cpp member_machine.cpp team_csv.cpp)
target_include_directories(flockxr_headless_member PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flockxr_headless_member PUBLIC flockxr::protocol flockxr::sim flockxr::scenario flockxr::result
  PRIVATE flockxr::admittance CLI11::CLI11 flockxr::options)

add_executable(flockxr-client main.cpp)
target_link_libraries(flockxr-client PRIVATE flockxr_headless_member flockxr_ws_client flockxr_run_recorder flockxr::scenario
  flockxr::options)
