// flockxr_mcap: recording throughput (50k small messages, zstd and lz4, through write(2) to a
// file in the temp directory, so mostly the page cache), Reader::open of a 30-minute recording
// (100k messages), and Reader::read of a random message (mostly a chunk decompression) or of
// the next one (a cache hit).
#include "mcap/reader.hpp"
#include "mcap/writer.hpp"

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace mcap = flockxr::mcap;

std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("flockxr-mcap-bench-" + std::to_string(::getpid()) + "-" + name)).string();
}

/// A small message like a pose or a team-state entry: 48..176 bytes, a third of it noise [bytes].
std::vector<std::uint8_t> message(std::uint64_t i, std::mt19937_64& rng) {
  std::vector<std::uint8_t> m(48 + (i % 5) * 32);
  for (std::size_t k = 0; k < m.size(); ++k) m[k] = k % 3 == 0 ? static_cast<std::uint8_t>(rng()) : static_cast<std::uint8_t>(k + i % 7);
  return m;
}

/// Writes `n` messages on 4 channels at `rate_hz` in total; returns the payload bytes.
std::uint64_t write_file(const std::string& path, mcap::Compression c, std::uint64_t n, double rate_hz) {
  mcap::WriterOptions options;
  options.compression = c;
  auto w = mcap::Writer::open(path, options);
  if (!w) throw std::runtime_error(w.error().reason);
  std::vector<std::uint16_t> channels;
  for (int k = 0; k < 4; ++k) channels.push_back(*(*w)->add_channel("/topic/" + std::to_string(k), "cdr", 0));
  std::mt19937_64 rng(1);
  std::uint64_t bytes = 0;
  const auto step = static_cast<std::uint64_t>(1e9 / rate_hz);
  for (std::uint64_t i = 0; i < n; ++i) {
    const auto m = message(i, rng);
    bytes += m.size();
    if (!(*w)->write(channels[i % 4], 1'000'000'000 + i * step, 0, m)) throw std::runtime_error("write failed");
  }
  if (!(*w)->close()) throw std::runtime_error("close failed");
  return bytes;
}

void BM_McapWrite(benchmark::State& state) {
  const auto c = static_cast<mcap::Compression>(state.range(0));
  const std::string path = temp_file("write.mcap");
  constexpr std::uint64_t kMessages = 50'000;
  std::uint64_t bytes = 0;
  for (auto _ : state) {
    std::filesystem::remove(path);
    bytes = write_file(path, c, kMessages, 1000.0);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kMessages));
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  state.SetLabel(std::string(mcap::compression_name(c)));
  std::filesystem::remove(path);
}
BENCHMARK(BM_McapWrite)
    ->Arg(static_cast<int>(mcap::Compression::kZstd))
    ->Arg(static_cast<int>(mcap::Compression::kLz4))
    ->Arg(static_cast<int>(mcap::Compression::kNone))
    ->Unit(benchmark::kMillisecond);

/// The recordings BM_McapOpen and BM_McapRead* read, removed at exit.
struct Recordings {
  std::map<mcap::Compression, std::string> paths;
  ~Recordings() {
    for (const auto& [c, path] : paths) std::filesystem::remove(path);
  }
};

/// A 30-minute recording of 100k messages (55 Hz), written once per compression.
const std::string& recording(mcap::Compression c) {
  static Recordings recordings;
  auto& path = recordings.paths[c];
  if (path.empty()) {
    path = temp_file(std::string("read-") + std::string(mcap::compression_name(c)) + ".mcap");
    std::filesystem::remove(path);
    write_file(path, c, 100'000, 100'000.0 / 1800.0);
  }
  return path;
}

void BM_McapOpen(benchmark::State& state) {
  const auto& path = recording(static_cast<mcap::Compression>(state.range(0)));
  for (auto _ : state) {
    auto r = mcap::Reader::open(path);
    if (!r) state.SkipWithError(r.error().reason.c_str());
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel(std::string(mcap::compression_name(static_cast<mcap::Compression>(state.range(0)))));
}
BENCHMARK(BM_McapOpen)->Arg(static_cast<int>(mcap::Compression::kZstd))->Unit(benchmark::kMillisecond);

void BM_McapReadRandom(benchmark::State& state) {
  const auto c = static_cast<mcap::Compression>(state.range(0));
  auto reader = mcap::Reader::open(recording(c));
  if (!reader) {
    state.SkipWithError(reader.error().reason.c_str());
    return;
  }
  std::vector<mcap::MessageRef> refs;
  for (const auto& [id, ch] : (*reader)->channels()) refs.insert(refs.end(), (*reader)->index(id).begin(), (*reader)->index(id).end());
  std::mt19937_64 rng(2);
  for (auto _ : state) {
    auto m = (*reader)->read(refs[rng() % refs.size()]);
    benchmark::DoNotOptimize(m);
  }
  state.counters["chunks"] = static_cast<double>((*reader)->chunk_indexes().size());
  state.SetLabel(std::string(mcap::compression_name(c)));
}
BENCHMARK(BM_McapReadRandom)
    ->Arg(static_cast<int>(mcap::Compression::kZstd))
    ->Arg(static_cast<int>(mcap::Compression::kLz4))
    ->Unit(benchmark::kMicrosecond);

void BM_McapReadNext(benchmark::State& state) {
  auto reader = mcap::Reader::open(recording(mcap::Compression::kZstd));
  if (!reader) {
    state.SkipWithError(reader.error().reason.c_str());
    return;
  }
  const auto& refs = (*reader)->index(1);
  std::size_t i = 0;
  for (auto _ : state) {
    auto m = (*reader)->read(refs[i]);
    benchmark::DoNotOptimize(m);
    i = (i + 1) % refs.size();
  }
}
BENCHMARK(BM_McapReadNext)->Unit(benchmark::kMicrosecond);

}  // namespace
