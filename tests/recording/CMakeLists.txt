# Recording and replay: the recorder and the replay timeline (doctest), and the server's
# recordings over 127.0.0.1 read by the reference MCAP readers (npm @mcap/core).
add_executable(flockxr_recording_tests recorder_test.cpp)
target_link_libraries(flockxr_recording_tests PRIVATE flockxr::recording flockxr_replay flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_recording_tests TEST_PREFIX "recording: ")

find_program(FLOCKXR_NODE_FOR_TESTS node REQUIRED)
add_test(NAME "recording: a session recorded, read by @mcap/core, torn by kill -9 and recovered, replayed, and a write failure"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/record_replay_test.sh $<TARGET_FILE:flockxr-server> $<TARGET_FILE:flockxr-client>
                 ${PROJECT_SOURCE_DIR}/deploy/scenarios/paper.yaml ${PROJECT_SOURCE_DIR}/schema/flockxr.fbs
                 $<TARGET_FILE:flatbuffers::flatc> ${FLOCKXR_NODE_FOR_TESTS})
set_tests_properties("recording: a session recorded, read by @mcap/core, torn by kill -9 and recovered, replayed, and a write failure"
                     PROPERTIES TIMEOUT 180)

# Domain 47 (see the list of DDS test domains in tests/CMakeLists.txt).
add_test(NAME "recording: a drone's DDS samples recorded as CDR with their ROS 2 definitions decode with @foxglove/rosmsg2-serialization"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds_recording_test.sh $<TARGET_FILE:flockxr-server> $<TARGET_FILE:flockxr-dronesim>
                 $<TARGET_FILE:flockxr-client> ${PROJECT_SOURCE_DIR}/deploy/scenarios/mixed.yaml ${PROJECT_SOURCE_DIR}/schema/flockxr.fbs
                 $<TARGET_FILE:flatbuffers::flatc> 47 ${FLOCKXR_NODE_FOR_TESTS})
set_tests_properties("recording: a drone's DDS samples recorded as CDR with their ROS 2 definitions decode with @foxglove/rosmsg2-serialization"
                     PROPERTIES TIMEOUT 120 ENVIRONMENT "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/tests/dds/cyclonedds-loopback.xml")
