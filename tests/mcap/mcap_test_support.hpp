#pragma once

// Shared by the MCAP tests: a scratch directory per test, deterministic payloads, and a file
// written with a known layout.

#include "mcap/writer.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace flockxr::mcap::test {

/// A fresh directory under the system temp dir, removed with the object.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  /// `name` inside the directory.
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  std::filesystem::path dir_;
};

/// A payload that depends on (channel, i): `size` bytes [bytes], partly compressible.
std::vector<std::uint8_t> payload(std::uint16_t channel, std::uint64_t i, std::size_t size);

/// The whole file as bytes.
std::vector<std::uint8_t> read_file(const std::string& path);
/// Removes `path` if it exists (so that the next writer creates it anew: on ext4 a file truncated
/// and rewritten is flushed at close, which makes loops of rewrites slow).
void remove_file(const std::string& path);
/// Writes `bytes` as the whole file (a new file).
void write_file(const std::string& path, const std::vector<std::uint8_t>& bytes);

}  // namespace flockxr::mcap::test
