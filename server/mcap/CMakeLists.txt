# flockxr_mcap: our own MCAP library (foxglove/mcap specification; no Debian package exists):
# records, chunk compression (zstd, lz4 frame), writer, indexed reader, recovery of torn files.
# Pure C++ (no CAF, no flatbuffers); headers included as "mcap/...".
find_package(PkgConfig REQUIRED)
pkg_check_modules(FLOCKXR_ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(FLOCKXR_LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(ZLIB REQUIRED)

add_library(flockxr_mcap
  records.cpp
  crc32.cpp
  compression.cpp
  file_io.cpp
  chunk_builder.cpp
  summary.cpp
  writer.cpp
  reader.cpp
  recover.cpp)
add_library(flockxr::mcap ALIAS flockxr_mcap)
target_include_directories(flockxr_mcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(flockxr_mcap PUBLIC flockxr::result
  PRIVATE PkgConfig::FLOCKXR_ZSTD PkgConfig::FLOCKXR_LZ4 ZLIB::ZLIB flockxr::options)
