# Session recordings in MCAP: the recorder (a writer thread per session run, off the control
# path) over the project's own MCAP library (server/mcap). No CAF here.
find_package(Threads REQUIRED)
find_package(FlatBuffers REQUIRED CONFIG)

# schema/flockxr.fbs as a binary schema (.bfbs), embedded: the recordings' flatbuffers schema.
set(bfbs_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(
  OUTPUT ${bfbs_dir}/wire_schema_bytes.cpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${bfbs_dir}
  COMMAND flatbuffers::flatc --schema -b -o ${bfbs_dir} ${PROJECT_SOURCE_DIR}/schema/flockxr.fbs
  COMMAND ${CMAKE_COMMAND} -DINPUT=${bfbs_dir}/flockxr.bfbs -DOUTPUT=${bfbs_dir}/wire_schema_bytes.cpp
          -DFUNCTION=flockxr::recording::wire_binary_schema -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/schema/flockxr.fbs ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
  COMMENT "flatc --schema -b: schema/flockxr.fbs -> flockxr.bfbs (embedded)")

add_library(flockxr_recording recording_config.cpp session_recorder.cpp topics.cpp ${bfbs_dir}/wire_schema_bytes.cpp)
add_library(flockxr::recording ALIAS flockxr_recording)
target_include_directories(flockxr_recording PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(flockxr_recording PUBLIC flockxr::protocol flockxr::result flockxr::mcap Threads::Threads
  PRIVATE flockxr::options)
