// recover(): torn files (cut at many offsets, or a writer killed with -9), corrupt CRCs, loose
// messages, and complete files.

#include "mcap/reader.hpp"
#include "mcap/recover.hpp"
#include "mcap/writer.hpp"
#include "mcap_test_support.hpp"

#include <doctest/doctest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

using namespace flockxr;
using namespace flockxr::mcap;
using flockxr::mcap::test::payload;
using flockxr::mcap::test::read_file;
using flockxr::mcap::test::ScratchDir;
using flockxr::mcap::test::write_file;

namespace {

/// A record of the data section: where it starts and ends [bytes] and its opcode.
struct Span {
  std::uint64_t start, end;
  Opcode op;
};

/// The records of `file`'s data section, from the Header's end to (without) the Data End.
std::vector<Span> data_records(const std::vector<std::uint8_t>& file, std::uint64_t* header_end) {
  std::vector<Span> out;
  std::size_t pos = kMagic.size();
  auto header = next_record(file, &pos);
  REQUIRE(header.ok());
  *header_end = pos;
  for (;;) {
    const std::size_t at = pos;
    auto rec = next_record(file, &pos);
    REQUIRE(rec.ok());
    REQUIRE(rec.value().has_value());
    const auto op = static_cast<Opcode>(rec.value()->opcode);
    out.push_back({at, pos, op});
    if (op == Opcode::kDataEnd) return out;
  }
}

/// A closed recording: a schema, two channels, attachments before and between chunks, metadata,
/// `messages` messages in small chunks.
void write_sample(const std::string& path, Compression c, int messages, std::size_t chunk_bytes = 2048) {
  WriterOptions options;
  options.compression = c;
  options.chunk_size_bytes = chunk_bytes;
  auto w = Writer::open(path, options);
  REQUIRE(w.ok());
  const auto s = (*w)->add_schema("T", "flatbuffer", std::vector<std::uint8_t>{1, 2, 3});
  REQUIRE(s.ok());
  const auto a = (*w)->add_channel("/a", "flatbuffer", *s);
  const auto b = (*w)->add_channel("/b", "json", 0);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  REQUIRE((*w)->add_attachment("first.txt", "text/plain", 1, std::vector<std::uint8_t>{'h', 'i'}).ok());
  for (int i = 0; i < messages; ++i) {
    const auto t = static_cast<std::uint64_t>(1000 + 10 * i);
    const std::uint16_t ch = i % 3 == 0 ? *b : *a;
    REQUIRE((*w)->write(ch, t, t, payload(ch, static_cast<std::uint64_t>(i), 60 + static_cast<std::size_t>(i % 7))).ok());
    if (i == messages / 2) {
      REQUIRE((*w)->add_attachment("middle.bin", "application/octet-stream", t, payload(9, 9, 300)).ok());
      REQUIRE((*w)->add_metadata("m", {{"k", "v"}}).ok());
    }
  }
  REQUIRE((*w)->close().ok());
}

/// (channel, sequence) -> payload of every message a reader finds.
std::map<std::pair<std::uint16_t, std::uint32_t>, std::vector<std::uint8_t>> all_messages(Reader& r) {
  std::map<std::pair<std::uint16_t, std::uint32_t>, std::vector<std::uint8_t>> out;
  for (const auto& [id, c] : r.channels()) {
    for (const auto& ref : r.index(id)) {
      auto m = r.read(ref);
      REQUIRE(m.ok());
      out[{m->channel_id, m->sequence}] = m->data;
    }
  }
  return out;
}

}  // namespace

TEST_CASE("a file cut at any offset: recover keeps exactly the whole chunks, attachments and metadata before the cut") {
  ScratchDir dir;
  const std::string full_path = dir.path("full.mcap");
  write_sample(full_path, Compression::kZstd, 240);
  const auto full = read_file(full_path);
  std::uint64_t header_end = 0;
  const auto records = data_records(full, &header_end);

  auto original = Reader::open(full_path);
  REQUIRE(original.ok());
  const auto messages = all_messages(**original);
  std::map<std::uint64_t, std::size_t> messages_per_chunk;  // chunk offset -> messages
  std::map<std::uint64_t, std::set<std::pair<std::uint16_t, std::uint32_t>>> chunk_messages;
  for (const auto& [id, c] : (*original)->channels()) {
    for (const auto& ref : (*original)->index(id)) {
      const auto offset = (*original)->chunk_indexes()[ref.chunk].chunk_start_offset;
      ++messages_per_chunk[offset];
      auto m = (*original)->read(ref);
      REQUIRE(m.ok());
      chunk_messages[offset].insert({m->channel_id, m->sequence});
    }
  }
  const std::size_t chunk_count = (*original)->chunk_indexes().size();
  REQUIRE(chunk_count >= 8);

  std::set<std::uint64_t> cuts;
  for (std::uint64_t c = 0; c < full.size(); c += 29) cuts.insert(c);
  for (const auto& r : records) {
    for (std::uint64_t d : {r.start, r.start + 1, r.end - 1, r.end}) cuts.insert(d);
  }
  const std::string torn_path = dir.path("torn.mcap");
  const std::string out_path = dir.path("recovered.mcap");
  for (const std::uint64_t cut : cuts) {
    CAPTURE(cut);
    write_file(torn_path, std::vector<std::uint8_t>(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(cut)));
    auto torn_reader = Reader::open(torn_path);
    REQUIRE(!torn_reader.ok());
    if (cut >= header_end) {
      CHECK(torn_reader.error().reason.find("incomplete") != std::string::npos);
      CHECK(torn_reader.error().reason.find("recover") != std::string::npos);
    }

    flockxr::mcap::test::remove_file(out_path);
    auto report = recover(torn_path, out_path);
    if (cut < header_end) {
      CHECK(!report.ok());
      continue;
    }
    REQUIRE_MESSAGE(report.ok(), report.error().reason);

    // What lies wholly before the cut.
    std::size_t chunks = 0, attachments = 0, metadata = 0, schemas = 0, channels = 0, expected_messages = 0;
    std::uint64_t last_whole = header_end;
    bool data_end = false;
    std::set<std::pair<std::uint16_t, std::uint32_t>> kept;
    for (const auto& r : records) {
      if (r.end > cut) break;
      last_whole = r.end;
      if (r.op == Opcode::kChunk) {
        ++chunks;
        expected_messages += messages_per_chunk[r.start];
        kept.insert(chunk_messages[r.start].begin(), chunk_messages[r.start].end());
      }
      attachments += r.op == Opcode::kAttachment;
      metadata += r.op == Opcode::kMetadata;
      schemas += r.op == Opcode::kSchema;
      channels += r.op == Opcode::kChannel;
      data_end |= r.op == Opcode::kDataEnd;
    }
    CHECK(report->chunks == chunks);
    CHECK(report->messages == expected_messages);
    CHECK(report->attachments == attachments);
    CHECK(report->metadata == metadata);
    CHECK(report->schemas == schemas);
    CHECK(report->channels == channels);
    if (chunks > 0) CHECK(channels == 2);  // written before any chunk
    CHECK(report->data_end_found == data_end);
    CHECK(report->bytes_dropped == (data_end ? 0 : cut - last_whole));
    CHECK(report->output_bytes == std::filesystem::file_size(out_path));

    auto recovered = Reader::open(out_path);
    REQUIRE_MESSAGE(recovered.ok(), recovered.error().reason);
    CHECK((*recovered)->statistics().message_count == expected_messages);
    CHECK((*recovered)->chunk_indexes().size() == chunks);
    const auto got = all_messages(**recovered);
    REQUIRE(got.size() == kept.size());
    for (const auto& [key, data] : got) {
      CHECK(kept.contains(key));
      CHECK(data == messages.at(key));
    }
    auto recovered_attachments = (*recovered)->attachments();
    REQUIRE(recovered_attachments.ok());
    CHECK(recovered_attachments->size() == attachments);
  }
}

TEST_CASE("a writer killed with -9 after flush(): recover keeps every flushed message and the attachments") {
  ScratchDir dir;
  const std::string path = dir.path("killed.mcap");
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    WriterOptions options;
    options.chunk_size_bytes = 1 << 30;
    options.chunk_max_duration_ns = 0;
    auto w = Writer::open(path, options);
    if (!w.ok()) ::_exit(2);
    const auto ch = (*w)->add_channel("/a", "json", 0);
    if (!ch.ok()) ::_exit(3);
    for (int i = 0; i < 100; ++i) {
      if (!(*w)->write(*ch, static_cast<std::uint64_t>(i), 0, payload(*ch, static_cast<std::uint64_t>(i), 30)).ok()) ::_exit(4);
    }
    if (!(*w)->add_attachment("a.txt", "text/plain", 5, std::vector<std::uint8_t>{'x'}).ok()) ::_exit(5);
    if (!(*w)->flush().ok()) ::_exit(6);
    for (int i = 100; i < 150; ++i) {  // buffered in the open chunk: lost with the process
      if (!(*w)->write(*ch, static_cast<std::uint64_t>(i), 0, payload(*ch, static_cast<std::uint64_t>(i), 30)).ok()) ::_exit(7);
    }
    ::kill(::getpid(), SIGKILL);
    ::_exit(8);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGKILL);

  auto torn = Reader::open(path);
  REQUIRE(!torn.ok());
  CHECK(torn.error().reason.find("recover") != std::string::npos);

  auto report = recover(path, dir.path("recovered.mcap"));
  REQUIRE(report.ok());
  CHECK(report->messages == 100);
  CHECK(report->chunks == 1);
  CHECK(report->attachments == 1);
  CHECK(report->bytes_dropped == 0);  // flush() left the file on a record boundary
  CHECK(!report->data_end_found);
  auto reader = Reader::open(dir.path("recovered.mcap"));
  REQUIRE(reader.ok());
  const auto& index = (*reader)->index(1);
  REQUIRE(index.size() == 100);
  for (std::size_t i = 0; i < index.size(); ++i) {
    auto m = (*reader)->read(index[i]);
    REQUIRE(m.ok());
    CHECK(m->sequence == i);
    CHECK(m->data == payload(1, i, 30));
  }
}

TEST_CASE("a chunk whose CRC does not match: the reader says so when it reads it, recover stops before it") {
  ScratchDir dir;
  for (const Compression c : {Compression::kNone, Compression::kZstd, Compression::kLz4}) {
    CAPTURE(compression_name(c));
    const std::string path = dir.path("crc.mcap");
    write_sample(path, c, 120);
    auto file = read_file(path);
    std::uint64_t header_end = 0;
    const auto records = data_records(file, &header_end);
    std::vector<Span> chunks;
    for (const auto& r : records) {
      if (r.op == Opcode::kChunk) chunks.push_back(r);
    }
    REQUIRE(chunks.size() >= 3);
    // Flip a byte inside the second chunk's records, near its end (in a payload).
    file[chunks[1].end - 5] ^= 0x5A;
    write_file(path, file);

    auto reader = Reader::open(path);
    REQUIRE(reader.ok());  // the summary is intact
    bool first_ok = false, second_failed = false;
    for (const auto& [id, ch] : (*reader)->channels()) {
      for (const auto& ref : (*reader)->index(id)) {
        const auto offset = (*reader)->chunk_indexes()[ref.chunk].chunk_start_offset;
        auto m = (*reader)->read(ref);
        if (offset == chunks[0].start) first_ok |= m.ok();
        if (offset == chunks[1].start) {
          REQUIRE(!m.ok());
          second_failed = true;
          if (c == Compression::kNone) CHECK(m.error().reason.find("CRC") != std::string::npos);
        }
      }
    }
    CHECK(first_ok);
    CHECK(second_failed);

    auto report = recover(path, dir.path("crc-recovered.mcap"));
    REQUIRE(report.ok());
    CHECK(report->chunks == 1);
    CHECK(report->bytes_dropped == file.size() - chunks[1].start);
    CHECK(report->stop_reason.find("offset " + std::to_string(chunks[1].start)) != std::string::npos);
    if (c == Compression::kNone) CHECK(report->stop_reason.find("CRC") != std::string::npos);
    auto recovered = Reader::open(dir.path("crc-recovered.mcap"));
    REQUIRE(recovered.ok());
    CHECK((*recovered)->statistics().message_count == report->messages);
  }
}

TEST_CASE("an attachment whose CRC does not match: attachments() fails, recover stops before it") {
  ScratchDir dir;
  const std::string path = dir.path("attach-crc.mcap");
  write_sample(path, Compression::kZstd, 60);
  auto file = read_file(path);
  std::uint64_t header_end = 0;
  const auto records = data_records(file, &header_end);
  const auto first = std::find_if(records.begin(), records.end(), [](const Span& r) { return r.op == Opcode::kAttachment; });
  REQUIRE(first != records.end());
  file[first->end - 6] ^= 1;  // the attachment's last data byte
  write_file(path, file);
  auto reader = Reader::open(path);
  REQUIRE(reader.ok());
  auto attachments = (*reader)->attachments();
  REQUIRE(!attachments.ok());
  CHECK(attachments.error().reason.find("CRC") != std::string::npos);
  auto report = recover(path, dir.path("out.mcap"));
  REQUIRE(report.ok());
  CHECK(report->attachments == 0);
  CHECK(report->chunks == 0);
  CHECK(report->bytes_dropped == file.size() - first->start);
}

TEST_CASE("recover of a whole file keeps everything and reports nothing dropped") {
  ScratchDir dir;
  const std::string path = dir.path("whole.mcap");
  write_sample(path, Compression::kLz4, 200);
  auto report = recover(path, dir.path("again.mcap"));
  REQUIRE(report.ok());
  CHECK(report->data_end_found);
  CHECK(report->bytes_dropped == 0);
  CHECK(report->stop_reason.empty());
  CHECK(report->messages == 200);
  CHECK(report->attachments == 2);
  CHECK(report->metadata == 1);
  auto a = Reader::open(path);
  auto b = Reader::open(dir.path("again.mcap"));
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK((*a)->statistics() == (*b)->statistics());
  CHECK(all_messages(**a) == all_messages(**b));
  CHECK((*a)->schemas() == (*b)->schemas());
  CHECK((*a)->channels() == (*b)->channels());
}

TEST_CASE("recover gathers messages written outside chunks (an unindexed file) into indexed chunks") {
  ScratchDir dir;
  const std::string path = dir.path("loose.mcap");
  std::vector<std::uint8_t> file(kMagic.begin(), kMagic.end());
  encode_header(file, Header{"", "someone else"});
  encode_schema(file, SchemaInfo{1, "S", "jsonschema", {'{', '}'}});
  encode_channel(file, ChannelInfo{3, 1, "/loose", "json", {}});
  for (std::uint32_t i = 0; i < 5; ++i) encode_message(file, 3, i, 100 + i, 100 + i, payload(3, i, 20));
  encode_attachment(file, 1, 1, "x", "text/plain", std::vector<std::uint8_t>{'x'});
  for (std::uint32_t i = 5; i < 8; ++i) encode_message(file, 3, i, 100 + i, 100 + i, payload(3, i, 20));
  encode_message(file, 4, 0, 200, 200, payload(4, 0, 20));  // channel 4 was never defined: corrupt
  encode_message(file, 3, 8, 300, 300, payload(3, 8, 20));
  write_file(path, file);

  CHECK(!Reader::open(path).ok());
  auto report = recover(path, dir.path("indexed.mcap"));
  REQUIRE(report.ok());
  CHECK(report->messages == 8);
  CHECK(report->attachments == 1);
  CHECK(report->stop_reason.find("channel 4") != std::string::npos);
  auto reader = Reader::open(dir.path("indexed.mcap"));
  REQUIRE(reader.ok());
  CHECK((*reader)->header().library == "someone else");
  const auto& index = (*reader)->index(3);
  REQUIRE(index.size() == 8);
  for (std::uint32_t i = 0; i < 8; ++i) {
    auto m = (*reader)->read(index[i]);
    REQUIRE(m.ok());
    CHECK(m->sequence == i);
    CHECK(m->data == payload(3, i, 20));
  }
}

TEST_CASE("recover refuses to write over its input and files that are not MCAP") {
  ScratchDir dir;
  const std::string path = dir.path("in.mcap");
  write_sample(path, Compression::kZstd, 10);
  const auto before = read_file(path);
  auto same = recover(path, path);
  REQUIRE(!same.ok());
  CHECK(read_file(path) == before);
  write_file(dir.path("text.txt"), std::vector<std::uint8_t>(100, 'a'));
  auto text = recover(dir.path("text.txt"), dir.path("out.mcap"));
  REQUIRE(!text.ok());
  CHECK(text.error().reason.find("not an MCAP") != std::string::npos);
  auto missing = recover(dir.path("missing.mcap"), dir.path("out.mcap"));
  REQUIRE(!missing.ok());
  CHECK(missing.error().kind == ErrorKind::kNotFound);
}
