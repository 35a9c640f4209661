#include "recording/recording_config.hpp"

namespace flockxr::recording {

bool parse_compression(const std::string& name, ChunkCompression& out) {
  if (name == "zstd") out = ChunkCompression::kZstd;
  else if (name == "lz4") out = ChunkCompression::kLz4;
  else if (name == "none") out = ChunkCompression::kNone;
  else return false;
  return true;
}

const char* to_string(ChunkCompression c) {
  switch (c) {
    case ChunkCompression::kZstd: return "zstd";
    case ChunkCompression::kLz4: return "lz4";
    default: return "none";
  }
}

}  // namespace flockxr::recording
