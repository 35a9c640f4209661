# flockxr_mcap: doctest unit tests, and the reference readers (npm @mcap/core) on files that
# mcap_sample_writer writes.
add_executable(flockxr_mcap_tests records_test.cpp writer_reader_test.cpp recover_test.cpp robustness_test.cpp
  mcap_test_support.cpp)
target_link_libraries(flockxr_mcap_tests PRIVATE flockxr::mcap flockxr_doctest_main flockxr::options)
doctest_discover_tests(flockxr_mcap_tests TEST_PREFIX "mcap: ")

add_executable(mcap_sample_writer mcap_sample_writer.cpp)
target_link_libraries(mcap_sample_writer PRIVATE flockxr::mcap flockxr::options)

# Node and webxr/node_modules (the @mcap packages) are needed, not the web build.
find_program(FLOCKXR_MCAP_NODE node)
if(FLOCKXR_MCAP_NODE AND EXISTS ${PROJECT_SOURCE_DIR}/webxr/node_modules/@mcap/core)
  add_test(NAME "mcap: the reference readers (npm @mcap/core) read our zstd, lz4 and uncompressed files, a torn one and its recovery"
           COMMAND ${FLOCKXR_MCAP_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/mcap_reference_test.mjs)
  set_tests_properties("mcap: the reference readers (npm @mcap/core) read our zstd, lz4 and uncompressed files, a torn one and its recovery"
    PROPERTIES TIMEOUT 60 ENVIRONMENT "FLOCKXR_MCAP_SAMPLE_WRITER=$<TARGET_FILE:mcap_sample_writer>;FLOCKXR_MCAP_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/reference"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/webxr)
endif()
if(NOT FLOCKXR_MCAP_NODE OR NOT EXISTS ${PROJECT_SOURCE_DIR}/webxr/node_modules/@mcap/core)
  message(WARNING "node or webxr/node_modules/@mcap/core missing: the MCAP reference-reader test is not registered")
endif()
