#include "mcap_test_support.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace flockxr::mcap::test {

ScratchDir::ScratchDir() {
  static std::atomic<int> counter{0};
  dir_ = std::filesystem::temp_directory_path() /
         ("flockxr-mcap-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir_);
  std::filesystem::create_directories(dir_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

std::vector<std::uint8_t> payload(std::uint16_t channel, std::uint64_t i, std::size_t size) {
  std::vector<std::uint8_t> out(size);
  std::uint64_t x = (std::uint64_t{channel} << 48) ^ (i * 0x9E3779B97F4A7C15ULL) ^ 0xD1B54A32D192ED03ULL;
  for (std::size_t k = 0; k < size; ++k) {
    if (k < size / 4) {  // a quarter random bytes, then a pattern: compressible, never constant
      x ^= x << 13;
      x ^= x >> 7;
      x ^= x << 17;
      out[k] = static_cast<std::uint8_t>(x);
    } else {
      out[k] = static_cast<std::uint8_t>(k + channel);
    }
  }
  return out;
}

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void remove_file(const std::string& path) { std::filesystem::remove(path); }

void write_file(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  // A new file rather than a truncated one: ext4 flushes a file truncated and rewritten at close.
  std::filesystem::remove(path);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace flockxr::mcap::test
