# libFuzzer targets (FLOCKXR_BUILD_FUZZERS, clang, built by scripts/fuzz.sh into build-fuzz/).
# Each links libFuzzer's main; the FlockXR libraries under them carry coverage, ASan and UBSan
# through flockxr_options (cmake/FlockxrSanitizers.cmake). Seeds: corpus/<target>/, and for the
# scenario and server_config targets the real deploy/ files, copied at build time (below).
function(flockxr_add_fuzzer name)
  add_executable(flockxr_fuzz_${name} ${name}_fuzzer.cpp)
  target_include_directories(flockxr_fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(flockxr_fuzz_${name} PRIVATE ${ARGN} flockxr::options)
  target_link_options(flockxr_fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

flockxr_add_fuzzer(protocol flockxr::protocol)
flockxr_add_fuzzer(dds_sample flockxr::dds)
flockxr_add_fuzzer(scenario flockxr::scenario)
# Seeds of the configuration targets derived at build time from the real files, into the fuzz
# build's own corpus folders (build-fuzz/corpus/<target>/, which scripts/fuzz.sh passes to each
# fuzzer beside the tree's hand-made seeds in corpus/<target>/): they never go stale.
# flockxr_fuzz_seeds_from(TARGET SCRIPT FILES...): each file through `cmake -P SCRIPT` into
# corpus/<TARGET>/deploy-<name>, built before the fuzzer.
function(flockxr_fuzz_seeds_from target script)
  set(seeds)
  foreach(file ${ARGN})
    get_filename_component(name ${file} NAME)
    get_filename_component(folder ${file} DIRECTORY)
    set(seed ${PROJECT_BINARY_DIR}/corpus/${target}/deploy-${name})
    file(RELATIVE_PATH shown ${PROJECT_SOURCE_DIR} ${file})
    add_custom_command(OUTPUT ${seed}
      COMMAND ${CMAKE_COMMAND} -DIN=${file} -DOUT=${seed} -DBASE_DIR=${folder} -P ${script}
      DEPENDS ${file} ${script}
      COMMENT "fuzz seed: ${shown}")
    list(APPEND seeds ${seed})
  endforeach()
  add_custom_target(flockxr_fuzz_${target}_corpus DEPENDS ${seeds})
  add_dependencies(flockxr_fuzz_${target} flockxr_fuzz_${target}_corpus)
endfunction()
# The scenarios: a `base:` is made absolute (the fuzzer parses its input as "fuzz.yaml", in the
# working directory).
file(GLOB flockxr_fuzz_scenario_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/deploy/scenarios/*.yaml)
flockxr_fuzz_seeds_from(scenario ${CMAKE_CURRENT_SOURCE_DIR}/scenario_seed.cmake ${flockxr_fuzz_scenario_files})
# The server's loader and router are built from their own sources, without the libraries
# they sit in (flockxr_server_config, flockxr_net): those would bring the Beast and CAF
# translation units, the slowest of the build, into the fuzz build for code never fuzzed.
find_package(yaml-cpp REQUIRED)
flockxr_add_fuzzer(server_config flockxr::scenario flockxr::drone flockxr::session yaml-cpp)
target_sources(flockxr_fuzz_server_config PRIVATE ${PROJECT_SOURCE_DIR}/server/config/server_config.cpp
  ${PROJECT_SOURCE_DIR}/server/recording/recording_config.cpp)
target_include_directories(flockxr_fuzz_server_config PRIVATE ${PROJECT_SOURCE_DIR}/server ${PROJECT_SOURCE_DIR}/actors)
target_compile_definitions(flockxr_fuzz_server_config PRIVATE FLOCKXR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The server configurations as they are: their `scenarios/...` resolve in the fuzzer's scratch
# folder, whose scenarios/ is deploy/scenarios.
file(GLOB flockxr_fuzz_server_config_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/deploy/server*.yaml)
flockxr_fuzz_seeds_from(server_config ${CMAKE_CURRENT_SOURCE_DIR}/copy_seed.cmake ${flockxr_fuzz_server_config_files})
flockxr_add_fuzzer(http_routes)
target_sources(flockxr_fuzz_http_routes PRIVATE ${PROJECT_SOURCE_DIR}/server/net/http_routes.cpp)
target_include_directories(flockxr_fuzz_http_routes PRIVATE ${PROJECT_SOURCE_DIR}/server)

# Writes the binary seeds (protocol/, dds_sample/) with the project's encoders.
add_executable(flockxr_fuzz_seeds seed_writer.cpp)
target_include_directories(flockxr_fuzz_seeds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flockxr_fuzz_seeds PRIVATE flockxr::protocol flockxr_wire_generated flockxr::dds flockxr::options)
