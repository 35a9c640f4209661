# libFuzzer targets (FLOCKXR_BUILD_FUZZERS, clang, built by scripts/fuzz.sh into build-fuzz/).
# Each links libFuzzer's main; the FlockXR libraries under them carry coverage, ASan and UBSan
# through flockxr_options (cmake/FlockxrSanitizers.cmake). Seeds: corpus/<target>/, and for the
# scenario target the real deploy/scenarios/*.yaml, copied at build time (below).
function(flockxr_add_fuzzer name)
  add_executable(flockxr_fuzz_${name} ${name}_fuzzer.cpp)
  target_include_directories(flockxr_fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(flockxr_fuzz_${name} PRIVATE ${ARGN} flockxr::options)
  target_link_options(flockxr_fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

flockxr_add_fuzzer(protocol flockxr::protocol)
flockxr_add_fuzzer(dds_sample flockxr::dds)
flockxr_add_fuzzer(scenario flockxr::scenario)
# Its seeds are the real scenario files, copied at build time into the fuzz build's own corpus
# folder (build-fuzz/corpus/scenario/, which scripts/fuzz.sh passes to the fuzzer beside the
# tree's seeds in corpus/scenario/): they never go stale. A `base:` is made absolute.
file(GLOB flockxr_fuzz_scenario_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/deploy/scenarios/*.yaml)
set(flockxr_fuzz_scenario_seeds)
foreach(file ${flockxr_fuzz_scenario_files})
  get_filename_component(name ${file} NAME)
  set(seed ${PROJECT_BINARY_DIR}/corpus/scenario/deploy-${name})
  add_custom_command(OUTPUT ${seed}
    COMMAND ${CMAKE_COMMAND} -DIN=${file} -DOUT=${seed} -DBASE_DIR=${PROJECT_SOURCE_DIR}/deploy/scenarios
            -P ${CMAKE_CURRENT_SOURCE_DIR}/scenario_seed.cmake
    DEPENDS ${file} ${CMAKE_CURRENT_SOURCE_DIR}/scenario_seed.cmake
    COMMENT "fuzz seed: deploy/scenarios/${name}")
  list(APPEND flockxr_fuzz_scenario_seeds ${seed})
endforeach()
add_custom_target(flockxr_fuzz_scenario_corpus DEPENDS ${flockxr_fuzz_scenario_seeds})
add_dependencies(flockxr_fuzz_scenario flockxr_fuzz_scenario_corpus)
# The server's loader and router are built from their own sources, without the libraries
# they sit in (flockxr_server_config, flockxr_net): those would bring the Beast and CAF
# translation units, the slowest of the build, into the fuzz build for code never fuzzed.
find_package(yaml-cpp REQUIRED)
flockxr_add_fuzzer(server_config flockxr::scenario flockxr::drone flockxr::session yaml-cpp)
target_sources(flockxr_fuzz_server_config PRIVATE ${PROJECT_SOURCE_DIR}/server/config/server_config.cpp
  ${PROJECT_SOURCE_DIR}/server/recording/recording_config.cpp)
target_include_directories(flockxr_fuzz_server_config PRIVATE ${PROJECT_SOURCE_DIR}/server ${PROJECT_SOURCE_DIR}/actors)
target_compile_definitions(flockxr_fuzz_server_config PRIVATE FLOCKXR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flockxr_add_fuzzer(http_routes)
target_sources(flockxr_fuzz_http_routes PRIVATE ${PROJECT_SOURCE_DIR}/server/net/http_routes.cpp)
target_include_directories(flockxr_fuzz_http_routes PRIVATE ${PROJECT_SOURCE_DIR}/server)

# Writes the binary seeds (protocol/, dds_sample/) with the project's encoders.
add_executable(flockxr_fuzz_seeds seed_writer.cpp)
target_include_directories(flockxr_fuzz_seeds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flockxr_fuzz_seeds PRIVATE flockxr::protocol flockxr_wire_generated flockxr::dds flockxr::options)
