# libFuzzer targets (FLOCKXR_BUILD_FUZZERS, clang, built by scripts/fuzz.sh into build-fuzz/).
# Each links libFuzzer's main; the FlockXR libraries under them carry coverage, ASan and UBSan
# through flockxr_options (cmake/FlockxrSanitizers.cmake). Seeds: corpus/<target>/.
function(flockxr_add_fuzzer name)
  add_executable(flockxr_fuzz_${name} ${name}_fuzzer.cpp)
  target_include_directories(flockxr_fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(flockxr_fuzz_${name} PRIVATE ${ARGN} flockxr::options)
  target_link_options(flockxr_fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

flockxr_add_fuzzer(protocol flockxr::protocol)
flockxr_add_fuzzer(dds_sample flockxr::dds)
flockxr_add_fuzzer(scenario flockxr::scenario)
# The server's loader and router are built from their own sources, without the libraries
# they sit in (flockxr_server_config, flockxr_net): those would bring the Beast and CAF
# translation units, the slowest of the build, into the fuzz build for code never fuzzed.
find_package(yaml-cpp REQUIRED)
flockxr_add_fuzzer(server_config flockxr::scenario flockxr::drone flockxr::session yaml-cpp)
target_sources(flockxr_fuzz_server_config PRIVATE ${PROJECT_SOURCE_DIR}/server/config/server_config.cpp)
target_include_directories(flockxr_fuzz_server_config PRIVATE ${PROJECT_SOURCE_DIR}/server ${PROJECT_SOURCE_DIR}/actors)
target_compile_definitions(flockxr_fuzz_server_config PRIVATE FLOCKXR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flockxr_add_fuzzer(http_routes)
target_sources(flockxr_fuzz_http_routes PRIVATE ${PROJECT_SOURCE_DIR}/server/net/http_routes.cpp)
target_include_directories(flockxr_fuzz_http_routes PRIVATE ${PROJECT_SOURCE_DIR}/server)

# Writes the binary seeds (protocol/, dds_sample/) with the project's encoders.
add_executable(flockxr_fuzz_seeds seed_writer.cpp)
target_include_directories(flockxr_fuzz_seeds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flockxr_fuzz_seeds PRIVATE flockxr::protocol flockxr_wire_generated flockxr::dds flockxr::options)
