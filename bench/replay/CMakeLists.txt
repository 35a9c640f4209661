# flockxr-replay-bench: open, seek and playback of a long (synthetic) recording.
find_package(CLI11 REQUIRED)
add_executable(flockxr-replay-bench replay_bench.cpp)
target_compile_definitions(flockxr-replay-bench PRIVATE
  FLOCKXR_DEFAULT_SCENARIO="${PROJECT_SOURCE_DIR}/deploy/scenarios/paper.yaml")
target_link_libraries(flockxr-replay-bench PRIVATE flockxr_replay flockxr::recording flockxr::mcap flockxr::protocol
  CLI11::CLI11 flockxr::options)

# flockxr-replay-viewers: viewers of flockxr-server --replay at a speed, and the server's CPU.
add_executable(flockxr-replay-viewers replay_viewers.cpp)
target_link_libraries(flockxr-replay-viewers PRIVATE flockxr_ws_client flockxr::protocol CLI11::CLI11 flockxr::options)

# flockxr-recorder-calls: what SessionRecorder::frame() costs the session's thread.
add_executable(flockxr-recorder-calls recorder_calls.cpp)
target_link_libraries(flockxr-recorder-calls PRIVATE flockxr::recording flockxr::protocol CLI11::CLI11 flockxr::options)
