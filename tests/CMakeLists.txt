# Unit tests of the pure cores: one doctest binary per core, discovered by ctest.
add_library(flockxr_doctest_main STATIC doctest_main.cpp)
target_link_libraries(flockxr_doctest_main PUBLIC doctest::doctest PRIVATE flockxr::options)

add_library(flockxr_test_support STATIC support/clouds.cpp support/scans.cpp)
target_include_directories(flockxr_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flockxr_test_support PUBLIC flockxr::map flockxr::sim PRIVATE flockxr::options)

add_executable(flockxr_map_tests map/occupancy_map_test.cpp map/change_journal_test.cpp map/distance_field_test.cpp
  common/result_test.cpp)
target_link_libraries(flockxr_map_tests PRIVATE flockxr::map flockxr_test_support flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_map_tests TEST_PREFIX "map: ")

# With the planner bench's scenes (bench/scenes.cpp): the exact clearance of their plans.
add_executable(flockxr_planner_tests planner/primitive_test.cpp planner/heuristic_test.cpp planner/planner_test.cpp
  ${PROJECT_SOURCE_DIR}/bench/scenes.cpp)
target_include_directories(flockxr_planner_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(flockxr_planner_tests PRIVATE flockxr::planner flockxr_test_support flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_planner_tests TEST_PREFIX "planner: ")

add_executable(flockxr_control_tests admittance/admittance_test.cpp team/team_test.cpp team/control_round_test.cpp
  team/control_loop_test.cpp)
target_link_libraries(flockxr_control_tests PRIVATE flockxr::admittance flockxr::team flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_control_tests TEST_PREFIX "control: ")

add_executable(flockxr_sim_tests sim/sim_test.cpp sim/scene_family_test.cpp sim/plan_following_operator_test.cpp
  sim/yaml_section_test.cpp sim/scenario_docs_test.cpp)
target_compile_definitions(flockxr_sim_tests PRIVATE FLOCKXR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(flockxr_sim_tests PRIVATE flockxr::sim flockxr::scenario flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_sim_tests TEST_PREFIX "sim: ")

# The experiment end to end, twice (about 15 s).
add_test(NAME "experiment: the paper's experiment writes its table and plots and repeats bit for bit"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiment/experiment_test.sh $<TARGET_FILE:flockxr-experiment>)

# Table II from a recording (flockxr-experiment --from-recording): the sample selection, and the
# analysis of small recordings written with the MCAP writer (what it writes, what it refuses).
add_executable(flockxr_experiment_recording_tests experiment/sample_selection_test.cpp
  experiment/from_recording_analysis_test.cpp)
target_link_libraries(flockxr_experiment_recording_tests PRIVATE flockxr_experiment_recording flockxr_run_recorder
  flockxr::recording flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_experiment_recording_tests TEST_PREFIX "experiment: ")
# A scripted session recorded by flockxr-server --record: the table from the recording equals
# the client's --metrics of the same run (about 40 s).
add_test(NAME "experiment: Table II from a session's recording equals the client's --metrics of the same run"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiment/from_recording_test.sh $<TARGET_FILE:flockxr-server>
                 $<TARGET_FILE:flockxr-client> $<TARGET_FILE:flockxr-experiment> ${PROJECT_SOURCE_DIR}/deploy/scenarios/paper.yaml)
set_tests_properties("experiment: Table II from a session's recording equals the client's --metrics of the same run"
                     PROPERTIES TIMEOUT 180)

add_executable(flockxr_session_tests session/control_lease_test.cpp session/admission_test.cpp session/display_name_test.cpp)
target_link_libraries(flockxr_session_tests PRIVATE flockxr::session flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_session_tests TEST_PREFIX "session: ")

add_executable(flockxr_protocol_tests protocol/codec_test.cpp protocol/server_frames_test.cpp)
target_link_libraries(flockxr_protocol_tests PRIVATE flockxr::protocol flockxr_wire_generated flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_protocol_tests TEST_PREFIX "protocol: ")

# Actor-level tests on CAF's test coordinator (CAF's own runner: one ctest entry).
add_executable(flockxr_session_actor_tests session/session_actor_test.cpp)
target_link_libraries(flockxr_session_actor_tests PRIVATE flockxr::actors flockxr_wire_generated flockxr_test_support flockxr::options)
add_test(NAME "actors: session (lease, roles, refusals) on the test coordinator" COMMAND flockxr_session_actor_tests)

# The actor pipeline under the real scheduler (about 5-12 s).
add_executable(flockxr_embedded_session_tests session/embedded_session_test.cpp)
target_compile_definitions(flockxr_embedded_session_tests PRIVATE FLOCKXR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(flockxr_embedded_session_tests PRIVATE flockxr_embedded flockxr_wire_generated flockxr::options)
add_test(NAME "actors: an operator drags the embedded team (real scheduler)" COMMAND flockxr_embedded_session_tests)
set_tests_properties("actors: an operator drags the embedded team (real scheduler)" PROPERTIES TIMEOUT 60)

# Over real sockets on 127.0.0.1 (each test binds a free port).
add_executable(flockxr_net_tests net/ws_integration_test.cpp net/hardening_test.cpp net/raw_http.cpp)
target_compile_definitions(flockxr_net_tests PRIVATE FLOCKXR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(flockxr_net_tests PRIVATE flockxr_embedded flockxr_net flockxr_ws_client flockxr_wire_generated
  flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_net_tests TEST_PREFIX "net: " PROPERTIES TIMEOUT 60)

# Hostile clients (issue 11) over real sockets on 127.0.0.1.
add_executable(flockxr_hostile_client_tests net/hostile_client_test.cpp)
target_compile_definitions(flockxr_hostile_client_tests PRIVATE FLOCKXR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(flockxr_hostile_client_tests PRIVATE flockxr_embedded flockxr_net flockxr_ws_client flockxr_wire_generated
  flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_hostile_client_tests TEST_PREFIX "net: " PROPERTIES TIMEOUT 60)

add_executable(flockxr_server_config_tests server/server_config_test.cpp server/session_access_config_test.cpp)
target_compile_definitions(flockxr_server_config_tests PRIVATE FLOCKXR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(flockxr_server_config_tests PRIVATE flockxr_server_config flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_server_config_tests TEST_PREFIX "server: ")

# The two programs as separate processes over 127.0.0.1 (about 30 s).
add_test(NAME "net: flockxr-client drives flockxr-server's team to the goal"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/net/client_server_test.sh $<TARGET_FILE:flockxr-server>
                 $<TARGET_FILE:flockxr-client> ${PROJECT_SOURCE_DIR}/deploy/scenarios/paper.yaml
                 ${PROJECT_SOURCE_DIR}/docs/experiment/table.csv)
set_tests_properties("net: flockxr-client drives flockxr-server's team to the goal" PROPERTIES TIMEOUT 150)

# Defect 2 of issue 11: the server accepts again after its descriptors ran out (about 5 s).
add_test(NAME "net: flockxr-server accepts again after its descriptors ran out"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/net/descriptor_exhaustion_test.sh $<TARGET_FILE:flockxr-server>
                 $<TARGET_FILE:flockxr-client> ${PROJECT_SOURCE_DIR}/deploy/scenarios/paper.yaml)
set_tests_properties("net: flockxr-server accepts again after its descriptors ran out" PROPERTIES TIMEOUT 60)

add_executable(flockxr_net_core_tests net/frame_queue_test.cpp net/client_address_test.cpp net/http_routes_test.cpp net/web_security_test.cpp
  net/read_boundary_test.cpp)
target_link_libraries(flockxr_net_core_tests PRIVATE flockxr_net flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_net_core_tests TEST_PREFIX "net: ")

# The one logger (common/log/): each line's program, level and component on stderr, the level
# filter for every component, whole lines from threads; net's budgeted lines through it.
add_executable(flockxr_log_tests log/log_test.cpp)
target_link_libraries(flockxr_log_tests PRIVATE flockxr::log flockxr_net flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_log_tests TEST_PREFIX "server: log: ")

add_executable(flockxr_core_actor_tests session/core_actors_test.cpp session/message_types_test.cpp)
target_link_libraries(flockxr_core_actor_tests PRIVATE flockxr::actors flockxr_wire_generated flockxr_test_support flockxr::options)
add_test(NAME "actors: map deltas and the team loop on the test coordinator" COMMAND flockxr_core_actor_tests)

# The drone link's core: sample validation, the inbox (pose pairing, silence), the failsafe.
add_executable(flockxr_drone_link_tests drone/link_core_test.cpp drone/frames_test.cpp)
target_link_libraries(flockxr_drone_link_tests PRIVATE flockxr::drone flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_drone_link_tests TEST_PREFIX "drone link: ")
# The scenario's drone entries (ROS 2 names, link profiles, frames) and the simulated PX4.
add_executable(flockxr_drone_profile_tests drone/drone_entry_test.cpp drone/px4_vehicle_test.cpp
               ${PROJECT_SOURCE_DIR}/clients/dronesim/px4_vehicle.cpp)
target_include_directories(flockxr_drone_profile_tests PRIVATE ${PROJECT_SOURCE_DIR}/clients/dronesim)
target_link_libraries(flockxr_drone_profile_tests PRIVATE flockxr::scenario flockxr::sim flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_drone_profile_tests TEST_PREFIX "drone profile: ")

# The DDS samples' C structs read into the core's views (no DDS traffic).
add_executable(flockxr_drone_wire_tests drone/link_wire_test.cpp)
target_link_libraries(flockxr_drone_wire_tests PRIVATE flockxr::dds flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_drone_wire_tests TEST_PREFIX "drone link: ")

# The DDS drone link between processes, loopback only (Cyclone bound to 127.0.0.1 without
# multicast); each test has its own domain id so that parallel tests never meet.
add_executable(flockxr_dds_bad_samples dds/bad_samples.cpp)
target_link_libraries(flockxr_dds_bad_samples PRIVATE flockxr::dds flockxr::options)
add_executable(flockxr_dds_command_probe dds/command_probe.cpp)
target_link_libraries(flockxr_dds_command_probe PRIVATE flockxr::dds flockxr::options)
# Each test that opens DDS has a domain of its own (they run in parallel): 41-44, 46, 61-62,
# 64-66 here and in the browser tests, 45 in link_tap_test.cpp, 63 in discovery_test.cpp, 60 in
# the container test.
set(FLOCKXR_DDS_TEST_ENV "CYCLONEDDS_URI=file://${CMAKE_CURRENT_SOURCE_DIR}/dds/cyclonedds-loopback.xml")
add_executable(flockxr_dds_discovery_tests dds/discovery_test.cpp)
target_link_libraries(flockxr_dds_discovery_tests PRIVATE flockxr::dds flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_dds_discovery_tests TEST_PREFIX "dds discovery: " PROPERTIES ENVIRONMENT "${FLOCKXR_DDS_TEST_ENV}")
# The link's tap for recordings (link_tap_test.cpp, domain 45), the samples' CDR and their ROS 2
# definitions; tap_dump writes tapped samples for the Node decoder below (domain 46).
add_library(flockxr_dds_tap_fixture STATIC dds/tap_fixture.cpp)
target_link_libraries(flockxr_dds_tap_fixture PUBLIC flockxr_dds_link PRIVATE flockxr::options)
add_executable(flockxr_dds_tap_tests dds/link_tap_test.cpp dds/cdr_test.cpp dds/ros2_definitions_test.cpp)
target_link_libraries(flockxr_dds_tap_tests PRIVATE flockxr_dds_tap_fixture flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_dds_tap_tests TEST_PREFIX "dds tap: " PROPERTIES ENVIRONMENT "${FLOCKXR_DDS_TEST_ENV}" TIMEOUT 60)
add_executable(flockxr_dds_tap_dump dds/tap_dump.cpp)
target_link_libraries(flockxr_dds_tap_dump PRIVATE flockxr_dds_tap_fixture flockxr::options)
# Outside FlockXR's code: @foxglove/rosmsg and @foxglove/rosmsg2-serialization from webxr/node_modules
# (scripts/install-deps.sh) parse the definitions and decode the tapped CDR.
find_program(FLOCKXR_NODE node)
if(FLOCKXR_NODE AND EXISTS ${PROJECT_SOURCE_DIR}/webxr/node_modules/@foxglove/rosmsg2-serialization)
  add_test(NAME "dds: tapped samples decode from their ros2msg definitions with @foxglove/rosmsg2-serialization"
           COMMAND ${FLOCKXR_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/dds/ros2_cdr_decode_test.mjs)
  set_tests_properties("dds: tapped samples decode from their ros2msg definitions with @foxglove/rosmsg2-serialization"
    PROPERTIES TIMEOUT 90
    ENVIRONMENT "FLOCKXR_TAP_DUMP=$<TARGET_FILE:flockxr_dds_tap_dump>;FLOCKXR_DDS_DOMAIN=46;${FLOCKXR_DDS_TEST_ENV}")
else()
  message(STATUS "node or webxr/node_modules/@foxglove missing: the tapped-CDR decode test is not registered")
endif()
set(FLOCKXR_SCENARIOS ${PROJECT_SOURCE_DIR}/deploy/scenarios)
add_test(NAME "dds: flockxr-server and flockxr-dronesim fly the team to the goal"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds/fleet_goal_test.sh $<TARGET_FILE:flockxr-server>
                 $<TARGET_FILE:flockxr-dronesim> $<TARGET_FILE:flockxr-client> ${FLOCKXR_SCENARIOS} 41
                 $<TARGET_FILE:flockxr_dds_command_probe>)
add_test(NAME "dds: a mavros-profile team (MAVROS' names, clouds in an optical frame) flies to the goal"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds/fleet_goal_test.sh $<TARGET_FILE:flockxr-server>
                 $<TARGET_FILE:flockxr-dronesim> $<TARGET_FILE:flockxr-client> ${FLOCKXR_SCENARIOS} 61
                 $<TARGET_FILE:flockxr_dds_command_probe> mavros)
add_test(NAME "dds: a px4-profile team (px4_msgs in NED) flies to the goal and leaves offboard when the heartbeat stops"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds/fleet_goal_test.sh $<TARGET_FILE:flockxr-server>
                 $<TARGET_FILE:flockxr-dronesim> $<TARGET_FILE:flockxr-client> ${FLOCKXR_SCENARIOS} 62
                 $<TARGET_FILE:flockxr_dds_command_probe> px4)
add_test(NAME "dds: a killed dronesim's drone is lost within 1 s, the mixed team goes on, a restart rejoins it"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds/kill_rejoin_test.sh $<TARGET_FILE:flockxr-server>
                 $<TARGET_FILE:flockxr-dronesim> $<TARGET_FILE:flockxr-client> ${FLOCKXR_SCENARIOS} 42)
add_test(NAME "dds: malformed samples on the domain are refused and counted, the server goes on"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds/bad_samples_test.sh $<TARGET_FILE:flockxr-server>
                 $<TARGET_FILE:flockxr_dds_bad_samples> $<TARGET_FILE:flockxr-client> ${FLOCKXR_SCENARIOS} 43)
set_tests_properties(
  "dds: flockxr-server and flockxr-dronesim fly the team to the goal"
  "dds: a mavros-profile team (MAVROS' names, clouds in an optical frame) flies to the goal"
  "dds: a px4-profile team (px4_msgs in NED) flies to the goal and leaves offboard when the heartbeat stops"
  "dds: a killed dronesim's drone is lost within 1 s, the mixed team goes on, a restart rejoins it"
  "dds: malformed samples on the domain are refused and counted, the server goes on"
  PROPERTIES ENVIRONMENT "${FLOCKXR_DDS_TEST_ENV}" TIMEOUT 180)

# Faults: kill -9 of the server while the fleet flies over DDS (failsafe hover, restart, rejoin).
add_test(NAME "dds: a killed server leaves every drone hovering within 0.6 s; after a restart the operator and drones are back"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds/server_kill_test.sh $<TARGET_FILE:flockxr-server>
                 $<TARGET_FILE:flockxr-dronesim> $<TARGET_FILE:flockxr-client> ${FLOCKXR_SCENARIOS} 64)
set_tests_properties("dds: a killed server leaves every drone hovering within 0.6 s; after a restart the operator and drones are back"
  PROPERTIES ENVIRONMENT "${FLOCKXR_DDS_TEST_ENV}" TIMEOUT 120)

# The soak's short form (60 s): churning members, handovers, a non-reader, dronesim killed and
# restarted; the long form is `tests/soak/soak.sh ... 600 ...` (docs/RELIABILITY.md).
find_package(CLI11 REQUIRED)
add_executable(flockxr-soak-clients soak/soak_clients.cpp)
target_link_libraries(flockxr-soak-clients PRIVATE flockxr_ws_client flockxr_wire_generated CLI11::CLI11 flockxr::options)
add_test(NAME "soak: 60 s of churning members, handovers, a non-reader and a killed dronesim; RSS and descriptors bounded"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/soak/soak.sh $<TARGET_FILE:flockxr-server> $<TARGET_FILE:flockxr-dronesim>
                 $<TARGET_FILE:flockxr-soak-clients> ${FLOCKXR_SCENARIOS} 60 65)
set_tests_properties("soak: 60 s of churning members, handovers, a non-reader and a killed dronesim; RSS and descriptors bounded"
  PROPERTIES ENVIRONMENT "${FLOCKXR_DDS_TEST_ENV}" TIMEOUT 150 LABELS soak)

# The containers' entry point and configuration, outside a container.
add_test(NAME "deploy: the entrypoint runs server and fleet from the container configuration; /healthz passes"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deploy/entrypoint_test.sh $<TARGET_FILE:flockxr-server>
                 $<TARGET_FILE:flockxr-dronesim> ${PROJECT_SOURCE_DIR}/deploy 44)
set_tests_properties("deploy: the entrypoint runs server and fleet from the container configuration; /healthz passes"
  PROPERTIES TIMEOUT 90)

# The containers for real (label `container`; skip with `ctest -LE container`): builds the image
# from this checkout on a bare debian:12 (its own dockerd and debootstrap where needed), runs the
# server and the fleet containers, DDS on loopback, domain 60. Alone, as it loads both cores:
# ~25 min cold, ~10 min after a source change, ~2 min when only deploy/ or docs/ changed.
add_test(NAME "container: the image builds on a bare Debian 12; server and fleet run by docker run and by compose, every drone live, clean stop"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deploy/container_test.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:flockxr-client> 60)
set_tests_properties("container: the image builds on a bare Debian 12; server and fleet run by docker run and by compose, every drone live, clean stop"
  PROPERTIES LABELS container RUN_SERIAL TRUE TIMEOUT 3000)

# Browser end to end: the real server and Debian's Chromium, headless, driven by playwright-core.
if(FLOCKXR_BUILD_BROWSER_TESTS AND FLOCKXR_BUILD_WEB)
  # drone_actions flies a simulated PX4 fleet (flockxr-dronesim) on the loopback DDS domain 66;
  # replay records a session flown by flockxr-client, then replays it (skipped while the server
  # lacks --record or --replay).
  foreach(name page_loads desktop_drag shared_session xr_drag degrade drone_actions url_params marker_contrast replay)
    add_test(NAME "browser: ${name}" COMMAND ${FLOCKXR_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/browser/${name}.test.mjs)
    set_tests_properties("browser: ${name}" PROPERTIES TIMEOUT 180
      ENVIRONMENT "FLOCKXR_SERVER=$<TARGET_FILE:flockxr-server>;FLOCKXR_CLIENT=$<TARGET_FILE:flockxr-client>;FLOCKXR_DRONESIM=$<TARGET_FILE:flockxr-dronesim>;FLOCKXR_SCENARIOS=${FLOCKXR_SCENARIOS};FLOCKXR_DDS_DOMAIN=66;${FLOCKXR_DDS_TEST_ENV};FLOCKXR_WEB_ROOT=${FLOCKXR_WEB_TEST_DIST};FLOCKXR_ARTIFACTS=${PROJECT_BINARY_DIR}/test-artifacts")
  endforeach()
  # Several pages each (url_params), a 40 s recording before the replay (replay): on a loaded
  # 2-core machine each page takes up to a minute to start in software GL.
  set_tests_properties("browser: url_params" "browser: replay" PROPERTIES TIMEOUT 420)
  add_test(NAME "browser: the production build carries no test hooks, the test build does"
           COMMAND ${FLOCKXR_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/browser/builds.test.mjs)
  set_tests_properties("browser: the production build carries no test hooks, the test build does" PROPERTIES TIMEOUT 30
    ENVIRONMENT "FLOCKXR_WEB_DIST=${FLOCKXR_WEB_DIST};FLOCKXR_WEB_TEST_DIST=${FLOCKXR_WEB_TEST_DIST}")
endif()

# The headless client's parts: the experiment's metrics from what a client sees over the wire,
# the member's state machine, the command line and the CSV writers.
add_executable(flockxr_client_tests clients/run_recorder_test.cpp clients/member_machine_test.cpp clients/client_options_test.cpp
  clients/team_csv_test.cpp)
target_link_libraries(flockxr_client_tests PRIVATE flockxr_run_recorder flockxr_headless_member flockxr_doctest_main
  flockxr::options)
doctest_discover_tests(flockxr_client_tests TEST_PREFIX "client: ")

# flockxr-client against flockxr-server as processes over 127.0.0.1 (about 3 s): a refused hello
# ends the client at once with exit 3 and the reason; without --tls a TLS server is named as such.
add_test(NAME "net: flockxr-client exits 3 at once when its hello is refused, and names --tls against a TLS server"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/clients/client_exit_test.sh $<TARGET_FILE:flockxr-server>
                 $<TARGET_FILE:flockxr-client> ${PROJECT_SOURCE_DIR}/deploy/scenarios/paper.yaml)
set_tests_properties("net: flockxr-client exits 3 at once when its hello is refused, and names --tls against a TLS server"
                     PROPERTIES TIMEOUT 90)

# The demo's run on a user's own scenario (about 20 s): its session named after it, its own
# operator (the operator model: it has no script) flown to its own goal.
add_test(NAME "net: the demo flies a user's own scenario in a session named after it, with its own operator, to its goal"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/clients/demo_session_test.sh $<TARGET_FILE:flockxr-server>
                 $<TARGET_FILE:flockxr-client> ${PROJECT_SOURCE_DIR}/deploy/scenarios)
set_tests_properties("net: the demo flies a user's own scenario in a session named after it, with its own operator, to its goal"
                     PROPERTIES TIMEOUT 150)

# doctest_discover_tests splits a test name at ';' into fragments that match no test and pass:
# such a test would never run.
add_test(NAME "lint: no doctest test name holds a semicolon (ctest would run nothing for it)"
         COMMAND sh -c "! grep -rnE 'TEST_CASE\\(\"[^\"]*;' '${CMAKE_CURRENT_SOURCE_DIR}'")

# The scene family study: its statistics and pairing (doctest), and a small family flown
# end to end as the method's bar (8 scenes, one per class, x 3 conditions x 1 seed; 38 s of CPU,
# about 20-25 s on 2 idle cores).
add_executable(flockxr_study_tests study/paired_stats_test.cpp)
target_link_libraries(flockxr_study_tests PRIVATE flockxr_study_core flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_study_tests TEST_PREFIX "study: ")
add_test(NAME "study: shared control reaches the goal on every class of a small scene family and no run collides"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study/study_family_test.sh $<TARGET_FILE:flockxr-study>)
set_tests_properties("study: shared control reaches the goal on every class of a small scene family and no run collides"
                     PROPERTIES TIMEOUT 600)

# flockxr-study --scenario FILE: a user's own scene (derived from paper.yaml, no script) in every
# condition, 2 seeds, and the family's report on it (about 15-30 s on 2 cores).
add_test(NAME "study: a scenario's own scene is flown in every condition and reported as a family is"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study/study_own_scene_test.sh $<TARGET_FILE:flockxr-study>
                 ${PROJECT_SOURCE_DIR}/deploy/scenarios)
set_tests_properties("study: a scenario's own scene is flown in every condition and reported as a family is"
                     PROPERTIES TIMEOUT 300)

# libFuzzer targets, in their own build (scripts/fuzz.sh configures build-fuzz/ with clang).
if(FLOCKXR_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# The fuzz and sanitizer suites build directories of their own (build-fuzz/, build-asan/,
# build-tsan/) and run alone (RUN_SERIAL): their builds take both cores, and the timed process
# tests must not share the machine with them. Costs: docs/RELIABILITY.md.
if(FLOCKXR_FUZZ_TESTS)
  add_test(NAME "fuzz: each fuzzer runs 30 s on its corpus without a crash"
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh 30)
  set_tests_properties("fuzz: each fuzzer runs 30 s on its corpus without a crash"
    PROPERTIES LABELS fuzz RUN_SERIAL TRUE TIMEOUT 2400)
endif()
# What scripts/sanitize.sh builds in build-asan/ and build-tsan/: one target per suite, so that
# make builds all of a suite's files in parallel (several --target goals are built one by one).
add_custom_target(flockxr_sanitize_asan)
add_dependencies(flockxr_sanitize_asan
  flockxr_map_tests flockxr_planner_tests flockxr_control_tests flockxr_sim_tests flockxr_session_tests
  flockxr_protocol_tests flockxr_drone_link_tests flockxr_drone_profile_tests flockxr_client_tests flockxr_study_tests
  flockxr_server_config_tests flockxr_net_core_tests                                            # unit
  flockxr_session_actor_tests flockxr_core_actor_tests flockxr_embedded_session_tests           # actors
  flockxr_net_tests flockxr_hostile_client_tests flockxr-server flockxr-client)                 # loopback
add_custom_target(flockxr_sanitize_tsan)
add_dependencies(flockxr_sanitize_tsan flockxr_session_actor_tests flockxr_core_actor_tests flockxr_embedded_session_tests)
if(FLOCKXR_SANITIZER_TESTS)
  add_test(NAME "sanitize: unit, actor and loopback tests under ASan+UBSan, actor tests under TSan"
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/sanitize.sh)
  set_tests_properties("sanitize: unit, actor and loopback tests under ASan+UBSan, actor tests under TSan"
    PROPERTIES LABELS sanitize RUN_SERIAL TRUE TIMEOUT 3600)
endif()
add_subdirectory(mcap)
add_subdirectory(recording)
