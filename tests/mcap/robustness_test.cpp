// Failures: write errors (a full device, a file-size limit mid-recording) and hostile files
// (random bytes, mutated files, huge lengths) for the Reader and recover().

#include "mcap/byte_io.hpp"
#include "mcap/reader.hpp"
#include "mcap/recover.hpp"
#include "mcap/writer.hpp"
#include "mcap_test_support.hpp"

#include <doctest/doctest.h>

#include <signal.h>
#include <sys/resource.h>

#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

using namespace flockxr;
using namespace flockxr::mcap;
using flockxr::mcap::test::payload;
using flockxr::mcap::test::read_file;
using flockxr::mcap::test::ScratchDir;
using flockxr::mcap::test::write_file;

namespace {

/// Sets the soft RLIMIT_FSIZE to `bytes` for the scope (writes beyond fail with EFBIG, SIGXFSZ ignored).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    REQUIRE(::getrlimit(RLIMIT_FSIZE, &saved_) == 0);
    saved_handler_ = ::signal(SIGXFSZ, SIG_IGN);
    rlimit limited = saved_;
    limited.rlim_cur = bytes;
    REQUIRE(::setrlimit(RLIMIT_FSIZE, &limited) == 0);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &saved_);
    ::signal(SIGXFSZ, saved_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_{};
  sighandler_t saved_handler_ = SIG_DFL;
};

/// Reads everything a Reader offers; any of it may fail, none of it may crash.
void read_everything(const std::string& path) {
  auto reader = Reader::open(path, 2);
  if (!reader.ok()) {
    CHECK(!reader.error().reason.empty());
    return;
  }
  for (const auto& [id, c] : (*reader)->channels()) {
    for (const auto& ref : (*reader)->index(id)) (void)(*reader)->read(ref);
  }
  (void)(*reader)->read_messages(0, ~std::uint64_t{0}, [](const Message&) { return true; });
  (void)(*reader)->attachments();
  (void)(*reader)->metadata();
}

void write_sample(const std::string& path) {
  WriterOptions options;
  options.chunk_size_bytes = 1024;
  auto w = Writer::open(path, options);
  REQUIRE(w.ok());
  const auto s = (*w)->add_schema("S", "flatbuffer", std::vector<std::uint8_t>{1, 2});
  REQUIRE(s.ok());
  const auto ch = (*w)->add_channel("/a", "flatbuffer", *s, {{"k", "v"}});
  REQUIRE(ch.ok());
  REQUIRE((*w)->add_attachment("a", "text/plain", 1, std::vector<std::uint8_t>(50, 'a')).ok());
  for (int i = 0; i < 60; ++i) REQUIRE((*w)->write(*ch, 10 * static_cast<std::uint64_t>(i), 0, payload(*ch, static_cast<std::uint64_t>(i), 50)).ok());
  REQUIRE((*w)->add_metadata("m", {{"a", "b"}}).ok());
  REQUIRE((*w)->close().ok());
}

}  // namespace

TEST_CASE("writing to /dev/full: open returns an Error naming the path and the reason") {
  auto w = Writer::open("/dev/full", {});
  REQUIRE(!w.ok());
  CHECK(w.error().kind == ErrorKind::kIo);
  CHECK(w.error().reason.find("/dev/full") != std::string::npos);
  CHECK(w.error().reason.find("No space left on device") != std::string::npos);
}

TEST_CASE("a write that fails mid-recording (file size limit): the Error names path and reason, is sticky, the file stays recoverable") {
  ScratchDir dir;
  const std::string path = dir.path("limited.mcap");
  Result<void> first_error;
  std::uint64_t written_ok = 0;
  {
    FileSizeLimit limit(20000);
    WriterOptions options;
    options.compression = Compression::kNone;
    options.chunk_size_bytes = 3000;
    auto w = Writer::open(path, options);
    REQUIRE(w.ok());
    const auto ch = (*w)->add_channel("/a", "json", 0);
    REQUIRE(ch.ok());
    for (int i = 0; i < 1000; ++i) {
      auto r = (*w)->write(*ch, static_cast<std::uint64_t>(i), 0, payload(*ch, static_cast<std::uint64_t>(i), 200));
      if (!r.ok()) {
        first_error = r;
        break;
      }
      ++written_ok;
    }
    REQUIRE(!first_error.ok());
    CHECK(first_error.error().kind == ErrorKind::kIo);
    CHECK(first_error.error().reason.find(path) != std::string::npos);
    CHECK(first_error.error().reason.find("File too large") != std::string::npos);
    // Every later call returns the same Error and adds nothing.
    const auto size_at_error = std::filesystem::file_size(path);
    CHECK(size_at_error <= 20000);
    auto again = (*w)->write(*ch, 5000, 0, payload(*ch, 1, 10));
    REQUIRE(!again.ok());
    CHECK(again.error().reason == first_error.error().reason);
    CHECK(!(*w)->add_metadata("m", {}).ok());
    CHECK(!(*w)->add_attachment("a", "text/plain", 1, {}).ok());
    CHECK(!(*w)->add_channel("/b", "json", 0).ok());
    CHECK(!(*w)->flush().ok());
    auto closed = (*w)->close();
    REQUIRE(!closed.ok());
    CHECK(closed.error().reason == first_error.error().reason);
    CHECK(std::filesystem::file_size(path) == size_at_error);
  }
  // The failed chunk was cut off again: the file ends on a whole record.
  auto report = recover(path, dir.path("recovered.mcap"));
  REQUIRE(report.ok());
  CHECK(report->bytes_dropped == 0);
  CHECK(report->chunks >= 4);
  CHECK(report->messages < written_ok);  // the open chunk's messages were in memory
  auto reader = Reader::open(dir.path("recovered.mcap"));
  REQUIRE(reader.ok());
  CHECK((*reader)->statistics().message_count == report->messages);
}

TEST_CASE("hostile files: random bytes, with and without the magic, give Errors, never a crash") {
  ScratchDir dir;
  const std::string path = dir.path("random.mcap");
  std::mt19937_64 rng(1234);
  for (int k = 0; k < 300; ++k) {
    std::vector<std::uint8_t> bytes(rng() % 600);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    if (k % 2 == 1 && bytes.size() > 30) {  // a plausible start: magic, Header
      std::vector<std::uint8_t> head(kMagic.begin(), kMagic.end());
      encode_header(head, Header{"", "x"});
      std::copy(head.begin(), head.end(), bytes.begin());
      if (k % 4 == 3) std::copy(kMagic.begin(), kMagic.end(), bytes.end() - 8);
    }
    write_file(path, bytes);
    auto r = Reader::open(path);
    CHECK(!r.ok());
    flockxr::mcap::test::remove_file(dir.path("out.mcap"));
    auto rec = recover(path, dir.path("out.mcap"));
    if (rec.ok()) read_everything(dir.path("out.mcap"));
  }
}

TEST_CASE("hostile files: a valid file with random bytes changed anywhere is read or refused, never a crash") {
  ScratchDir dir;
  const std::string good = dir.path("good.mcap");
  write_sample(good);
  const auto original = read_file(good);
  std::mt19937_64 rng(99);
  const std::string path = dir.path("mutated.mcap");
  for (int k = 0; k < 400; ++k) {
    auto bytes = original;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f) {
      // Half the time inside the summary and footer, where the offsets and lengths are.
      const std::size_t from = k % 2 == 0 ? bytes.size() * 2 / 3 : 0;
      const std::size_t at = from + rng() % (bytes.size() - from);
      bytes[at] = k % 3 == 0 ? 0xFF : static_cast<std::uint8_t>(rng());
    }
    write_file(path, bytes);
    read_everything(path);
    flockxr::mcap::test::remove_file(dir.path("out.mcap"));
    auto rec = recover(path, dir.path("out.mcap"));
    if (rec.ok()) read_everything(dir.path("out.mcap"));
  }
}

TEST_CASE("hostile files: huge lengths and offsets in the summary are refused before anything is allocated") {
  ScratchDir dir;
  const std::string path = dir.path("huge.mcap");
  /// A file with one channel and whatever summary records `summary` appends.
  auto build = [&](const std::function<void(std::vector<std::uint8_t>&)>& summary, std::uint32_t data_end_crc = 0) {
    std::vector<std::uint8_t> file(kMagic.begin(), kMagic.end());
    encode_header(file, Header{"", "hostile"});
    encode_channel(file, ChannelInfo{1, 0, "/a", "json", {}});
    encode_data_end(file, data_end_crc);
    const std::uint64_t summary_start = file.size();
    encode_channel(file, ChannelInfo{1, 0, "/a", "json", {}});
    summary(file);
    encode_footer(file, Footer{summary_start, 0, 0});
    file.insert(file.end(), kMagic.begin(), kMagic.end());
    write_file(path, file);
    return Reader::open(path);
  };
  SUBCASE("the baseline file opens") { CHECK(build([](auto&) {}).ok()); }
  SUBCASE("a chunk of 2^40 bytes uncompressed") {
    auto r = build([](auto& f) { encode_chunk_index(f, ChunkIndex{0, 0, 32, 20, {}, 0, "zstd", 10, std::uint64_t{1} << 40}); });
    REQUIRE(!r.ok());
    CHECK(r.error().kind == ErrorKind::kUnsupported);
  }
  SUBCASE("a chunk index beyond the file") {
    auto r = build([](auto& f) { encode_chunk_index(f, ChunkIndex{0, 0, 1u << 30, 100, {{1, 0}}, 50, "", 10, 10}); });
    REQUIRE(!r.ok());
    CHECK(r.error().reason.find("outside") != std::string::npos);
  }
  SUBCASE("a chunk index whose length wraps around 2^64") {
    auto r = build([](auto& f) { encode_chunk_index(f, ChunkIndex{0, 0, 30, ~std::uint64_t{0} - 10, {{1, 0}}, 50, "", 10, 10}); });
    REQUIRE(!r.ok());
  }
  SUBCASE("many chunk indexes pointing at the same bytes") {
    auto r = build([](auto& f) {
      for (int i = 0; i < 1000; ++i) encode_chunk_index(f, ChunkIndex{0, 0, 32, 30, {{1, 0}}, 10, "", 10, 10});
    });
    REQUIRE(!r.ok());
    CHECK(r.error().reason.find("cover more bytes") != std::string::npos);
  }
  SUBCASE("an attachment index beyond the data section") {
    auto r = build([](auto& f) { encode_attachment_index(f, AttachmentIndex{20, ~std::uint64_t{0}, 0, 0, 5, "a", "b"}); });
    REQUIRE(!r.ok());
  }
  SUBCASE("a summary record whose length runs past the footer") {
    auto r = build([](auto& f) {
      f.push_back(static_cast<std::uint8_t>(Opcode::kStatistics));
      ByteWriter(f).u64(std::uint64_t{1} << 62);
    });
    REQUIRE(!r.ok());
  }
  SUBCASE("a channel naming a schema the summary lacks") {
    auto r = build([](auto& f) { encode_channel(f, ChannelInfo{2, 9, "/b", "cdr", {}}); });
    REQUIRE(!r.ok());
  }
  SUBCASE("a footer whose summary start lies beyond the file, or before the header's end") {
    for (const std::uint64_t start : {std::uint64_t{1} << 50, std::uint64_t{3}}) {
      std::vector<std::uint8_t> file(kMagic.begin(), kMagic.end());
      encode_header(file, Header{"", "hostile"});
      encode_data_end(file, 0);
      encode_footer(file, Footer{start, 0, 0});
      file.insert(file.end(), kMagic.begin(), kMagic.end());
      write_file(path, file);
      CHECK(!Reader::open(path).ok());
    }
  }
  SUBCASE("a data-section chunk whose length is 2^62: recover stops there") {
    std::vector<std::uint8_t> file(kMagic.begin(), kMagic.end());
    encode_header(file, Header{"", "hostile"});
    encode_channel(file, ChannelInfo{1, 0, "/a", "json", {}});
    file.push_back(static_cast<std::uint8_t>(Opcode::kChunk));
    ByteWriter(file).u64(std::uint64_t{1} << 62);
    file.resize(file.size() + 100, 0);
    write_file(path, file);
    auto report = recover(path, dir.path("out.mcap"));
    REQUIRE(report.ok());
    CHECK(report->channels == 1);
    CHECK(report->bytes_dropped == 109);
    CHECK(report->stop_reason.find("past the end") != std::string::npos);
  }
  SUBCASE("a data-section chunk claiming 2^40 bytes uncompressed: recover refuses it") {
    std::vector<std::uint8_t> file(kMagic.begin(), kMagic.end());
    encode_header(file, Header{"", "hostile"});
    const std::vector<std::uint8_t> records(40, 0);
    encode_chunk(file, ChunkView{0, 0, std::uint64_t{1} << 40, 0, "zstd", records});
    write_file(path, file);
    auto report = recover(path, dir.path("out.mcap"));
    REQUIRE(report.ok());
    CHECK(report->chunks == 0);
    CHECK(!report->stop_reason.empty());
  }
}
