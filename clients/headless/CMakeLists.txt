# The headless client: a blocking WebSocket client of the protocol (Boost.Beast).
find_package(Boost 1.81 REQUIRED)
find_package(OpenSSL REQUIRED)
add_library(flockxr_ws_client ws_client.cpp)
target_include_directories(flockxr_ws_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flockxr_ws_client PUBLIC flockxr::protocol PRIVATE Boost::headers OpenSSL::SSL OpenSSL::Crypto
  flockxr::options)

find_package(CLI11 REQUIRED)
# The experiment's metrics from what a client sees (pure; unit-tested).
add_library(flockxr_run_recorder run_recorder.cpp)
target_include_directories(flockxr_run_recorder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flockxr_run_recorder PUBLIC flockxr_experiment_core PRIVATE flockxr::options)

add_executable(flockxr-client main.cpp)
target_link_libraries(flockxr-client PRIVATE flockxr_ws_client flockxr_run_recorder flockxr::scenario flockxr_wire_generated
  CLI11::CLI11 flockxr::options)
