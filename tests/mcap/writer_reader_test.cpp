// Writer and Reader: round trips per compression, chunk rolling, message indexes and seeking,
// attachments and metadata, statistics, out-of-order log times.

#include "mcap/byte_io.hpp"
#include "mcap/reader.hpp"
#include "mcap/writer.hpp"
#include "mcap_test_support.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

using namespace flockxr;
using namespace flockxr::mcap;
using flockxr::mcap::test::payload;
using flockxr::mcap::test::ScratchDir;

namespace {

/// One message as the test wrote it.
struct Sent {
  std::uint16_t channel;
  std::uint32_t sequence;
  std::uint64_t log_ns;
  std::uint64_t publish_ns;
  std::vector<std::uint8_t> data;
};

/// A recording of three channels over `seconds` [s]: /state at 50 Hz (300 bytes), /pose at 100 Hz
/// (40 bytes), /events at 2 Hz (json); log times jitter back by up to `jitter_ns` [ns].
std::vector<Sent> write_recording(Writer& w, double seconds, std::uint64_t jitter_ns = 0) {
  const std::vector<std::uint8_t> fbs = {'B', 'F', 'B', 'S', 1, 2, 3};
  const auto s1 = w.add_schema("flockxr.TeamState", "flatbuffer", fbs);
  const auto s2 = w.add_schema("geometry_msgs/msg/Pose", "ros2msg", std::vector<std::uint8_t>{'f', '6', '4'});
  REQUIRE(s1.ok());
  REQUIRE(s2.ok());
  const auto state = w.add_channel("/state", "flatbuffer", *s1);
  const auto pose = w.add_channel("/pose", "cdr", *s2, {{"offered_qos_profiles", ""}});
  const auto events = w.add_channel("/events", "json", 0);
  REQUIRE(state.ok());
  REQUIRE(pose.ok());
  REQUIRE(events.ok());
  std::vector<Sent> sent;
  std::map<std::uint16_t, std::uint32_t> seq;
  std::mt19937_64 rng(42);
  const std::uint64_t end_ns = static_cast<std::uint64_t>(seconds * 1e9);
  const std::uint64_t t0 = 1'700'000'000'000'000'000ULL;
  for (std::uint64_t t = 0; t < end_ns; t += 10'000'000) {  // 100 Hz ticks
    auto send = [&](std::uint16_t ch, std::vector<std::uint8_t> data) {
      const std::uint64_t back = jitter_ns == 0 ? 0 : rng() % jitter_ns;
      const std::uint64_t log = t0 + t + 5'000'000 - back;
      Sent s{ch, seq[ch]++, log, log - 1000, std::move(data)};
      REQUIRE(w.write(s.channel, s.log_ns, s.publish_ns, s.data).ok());
      sent.push_back(std::move(s));
    };
    const std::uint64_t tick = t / 10'000'000;
    send(*pose, payload(*pose, tick, 40));
    if (tick % 2 == 0) send(*state, payload(*state, tick, 300));
    if (tick % 50 == 0) {
      const std::string json = "{\"tick\":" + std::to_string(tick) + "}";
      send(*events, std::vector<std::uint8_t>(json.begin(), json.end()));
    }
  }
  return sent;
}

std::unique_ptr<Reader> open_reader(const std::string& path, std::size_t cache_chunks = Reader::kDefaultCacheChunks) {
  auto r = Reader::open(path, cache_chunks);
  REQUIRE_MESSAGE(r.ok(), (r.ok() ? "" : r.error().reason));
  return std::move(r.value());
}

/// Every message read back through the per-channel indexes equals what was sent.
void check_all_messages(Reader& reader, const std::vector<Sent>& sent) {
  std::map<std::uint16_t, std::vector<const Sent*>> by_channel;
  for (const auto& s : sent) by_channel[s.channel].push_back(&s);
  for (auto& [channel, list] : by_channel) {
    std::stable_sort(list.begin(), list.end(), [](const Sent* a, const Sent* b) { return a->log_ns < b->log_ns; });
    const auto& index = reader.index(channel);
    REQUIRE(index.size() == list.size());
    for (std::size_t i = 0; i < index.size(); ++i) {
      CHECK(index[i].log_time_ns == list[i]->log_ns);
      auto m = reader.read(index[i]);
      REQUIRE(m.ok());
      CHECK(m->channel_id == channel);
      CHECK(m->sequence == list[i]->sequence);
      CHECK(m->log_time_ns == list[i]->log_ns);
      CHECK(m->publish_time_ns == list[i]->publish_ns);
      CHECK(m->data == list[i]->data);
    }
  }
}

}  // namespace

TEST_CASE("a recording round-trips with zstd, lz4 and no compression: schemas, channels, every message") {
  ScratchDir dir;
  for (const Compression c : {Compression::kZstd, Compression::kLz4, Compression::kNone}) {
    CAPTURE(compression_name(c));
    const std::string path = dir.path(std::string("rt-") + std::string(compression_name(c)) + ".mcap");
    WriterOptions options;
    options.profile = "";
    options.library = "flockxr-test 1";
    options.compression = c;
    options.chunk_size_bytes = 16 << 10;
    std::vector<Sent> sent;
    {
      auto w = Writer::open(path, options);
      REQUIRE(w.ok());
      sent = write_recording(**w, 3.0);
      REQUIRE((*w)->close().ok());
      CHECK((*w)->bytes_written() == std::filesystem::file_size(path));
    }
    auto reader = open_reader(path);
    CHECK(reader->header().library == "flockxr-test 1");
    REQUIRE(reader->schemas().size() == 2);
    CHECK(reader->schemas().at(1).name == "flockxr.TeamState");
    CHECK(reader->schemas().at(1).encoding == "flatbuffer");
    CHECK(reader->schemas().at(1).data == std::vector<std::uint8_t>{'B', 'F', 'B', 'S', 1, 2, 3});
    REQUIRE(reader->channels().size() == 3);
    const auto pose = reader->channel_by_topic("/pose");
    REQUIRE(pose.has_value());
    CHECK(reader->channels().at(*pose).message_encoding == "cdr");
    CHECK(reader->channels().at(*pose).schema_id == 2);
    CHECK(reader->channels().at(*pose).metadata.at("offered_qos_profiles").empty());
    CHECK(reader->channels().at(*reader->channel_by_topic("/events")).schema_id == 0);
    CHECK(!reader->channel_by_topic("/nothing").has_value());
    CHECK(reader->index(999).empty());
    CHECK(reader->chunk_indexes().size() > 3);
    for (const auto& ci : reader->chunk_indexes()) CHECK(ci.compression == compression_name(c));
    check_all_messages(*reader, sent);
  }
}

TEST_CASE("compression makes the file smaller than none, and the three files hold the same messages") {
  ScratchDir dir;
  std::map<Compression, std::uintmax_t> sizes;
  for (const Compression c : {Compression::kZstd, Compression::kLz4, Compression::kNone}) {
    const std::string path = dir.path("size.mcap");
    WriterOptions options;
    options.compression = c;
    auto w = Writer::open(path, options);
    REQUIRE(w.ok());
    const auto sent = write_recording(**w, 2.0);
    REQUIRE((*w)->close().ok());
    sizes[c] = std::filesystem::file_size(path);
    auto reader = open_reader(path);
    check_all_messages(*reader, sent);
  }
  CHECK(sizes[Compression::kZstd] < sizes[Compression::kNone] * 3 / 4);
  CHECK(sizes[Compression::kLz4] < sizes[Compression::kNone] * 9 / 10);
}

TEST_CASE("a chunk closes when its uncompressed records reach chunk_size_bytes") {
  ScratchDir dir;
  const std::string path = dir.path("size.mcap");
  WriterOptions options;
  options.chunk_size_bytes = 4096;
  options.chunk_max_duration_ns = 0;  // size only
  auto w = Writer::open(path, options);
  REQUIRE(w.ok());
  const auto ch = (*w)->add_channel("/a", "json", 0);
  REQUIRE(ch.ok());
  const std::size_t record = kRecordPrefixBytes + 22 + 100;  // each message record [bytes]
  for (int i = 0; i < 1000; ++i) {
    REQUIRE((*w)->write(*ch, 1000 + static_cast<std::uint64_t>(i), 1000, payload(*ch, static_cast<std::uint64_t>(i), 100)).ok());
    CHECK((*w)->buffered_bytes() < 4096);
  }
  REQUIRE((*w)->close().ok());
  auto reader = open_reader(path);
  const auto& chunks = reader->chunk_indexes();
  const std::size_t per_chunk = (4096 + record - 1) / record;  // the message that reaches 4096 closes it
  CHECK(chunks.size() == (1000 + per_chunk - 1) / per_chunk);
  for (std::size_t i = 0; i + 1 < chunks.size(); ++i) {
    CHECK(chunks[i].uncompressed_size == per_chunk * record);
    CHECK(chunks[i].uncompressed_size >= 4096);
    CHECK(chunks[i].uncompressed_size < 4096 + record);
  }
  CHECK(reader->statistics().chunk_count == chunks.size());
}

TEST_CASE("a chunk closes when the log-time span of its messages reaches chunk_max_duration_ns") {
  ScratchDir dir;
  const std::string path = dir.path("duration.mcap");
  WriterOptions options;
  options.chunk_size_bytes = 1 << 30;
  options.chunk_max_duration_ns = 100'000'000;  // 100 ms
  auto w = Writer::open(path, options);
  REQUIRE(w.ok());
  const auto ch = (*w)->add_channel("/a", "json", 0);
  REQUIRE(ch.ok());
  for (std::uint64_t t = 0; t <= 1'000'000'000; t += 10'000'000) {  // 101 messages, 10 ms apart
    REQUIRE((*w)->write(*ch, t, t, payload(*ch, t, 10)).ok());
  }
  REQUIRE((*w)->close().ok());
  auto reader = open_reader(path);
  const auto& chunks = reader->chunk_indexes();
  REQUIRE(chunks.size() == 10);  // 9 chunks of 11 messages (0..100 ms), then 2
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    CHECK(chunks[i].message_start_time_ns == i * 110'000'000);
    CHECK(chunks[i].message_end_time_ns - chunks[i].message_start_time_ns == (i + 1 < chunks.size() ? 100'000'000 : 10'000'000));
  }
}

TEST_CASE("the message indexes give every message's place: seek by log time, ranges over all channels, a stop") {
  ScratchDir dir;
  const std::string path = dir.path("seek.mcap");
  WriterOptions options;
  options.chunk_size_bytes = 8 << 10;
  std::vector<Sent> sent;
  {
    auto w = Writer::open(path, options);
    REQUIRE(w.ok());
    sent = write_recording(**w, 5.0);
    REQUIRE((*w)->close().ok());
  }
  auto reader = open_reader(path, /*cache_chunks=*/2);

  // Seek: the first /state message at or after t.
  const auto state = *reader->channel_by_topic("/state");
  const auto& index = reader->index(state);
  REQUIRE(index.size() == 250);
  const std::uint64_t t = index[123].log_time_ns - 1;
  const auto it = std::lower_bound(index.begin(), index.end(), t,
                                   [](const MessageRef& r, std::uint64_t v) { return r.log_time_ns < v; });
  REQUIRE(it != index.end());
  CHECK(it - index.begin() == 123);
  auto m = reader->read(*it);
  REQUIRE(m.ok());
  CHECK(m->sequence == 123);

  // Random access across chunks with a cache of 2 chunks.
  std::mt19937 rng(3);
  for (int k = 0; k < 200; ++k) {
    const std::size_t i = rng() % index.size();
    auto r = reader->read(index[i]);
    REQUIRE(r.ok());
    CHECK(r->sequence == i);
    CHECK(r->data == payload(state, 2 * i, 300));
  }

  // A range over every channel: exactly the messages in [start, end), in log-time order.
  const std::uint64_t start = sent[100].log_ns;
  const std::uint64_t end = sent[700].log_ns;
  std::vector<Message> got;
  REQUIRE(reader->read_messages(start, end, [&](const Message& msg) {
    got.push_back(msg);
    return true;
  }).ok());
  std::vector<const Sent*> expected;
  for (const auto& s : sent) {
    if (s.log_ns >= start && s.log_ns < end) expected.push_back(&s);
  }
  REQUIRE(got.size() == expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    CHECK(got[i].log_time_ns == expected[i]->log_ns);  // monotonic here: same order as written
    CHECK(got[i].channel_id == expected[i]->channel);
    CHECK(got[i].data == expected[i]->data);
  }

  // visit returning false stops at once.
  int visited = 0;
  REQUIRE(reader->read_messages(0, ~std::uint64_t{0}, [&](const Message&) { return ++visited < 5; }).ok());
  CHECK(visited == 5);
  // An empty range visits nothing.
  REQUIRE(reader->read_messages(end, start, [&](const Message&) { return ++visited > 0; }).ok());
  CHECK(visited == 5);

  // A ref that points nowhere is an Error, not a crash.
  MessageRef bad = index[0];
  bad.offset += 3;
  CHECK(!reader->read(bad).ok());
  bad = index[0];
  bad.chunk = reader->chunk_indexes().size();
  CHECK(!reader->read(bad).ok());
  bad = index[0];
  bad.channel_id = *reader->channel_by_topic("/pose");
  CHECK(!reader->read(bad).ok());
}

TEST_CASE("attachments and metadata round-trip and are indexed in the summary") {
  ScratchDir dir;
  const std::string path = dir.path("attach.mcap");
  std::vector<std::uint8_t> binary(70000);
  for (std::size_t i = 0; i < binary.size(); ++i) binary[i] = static_cast<std::uint8_t>(i * 31 + 7);
  const std::string yaml = "name: paper\ndrones: 5\n";
  {
    auto w = Writer::open(path, {});
    REQUIRE(w.ok());
    const auto ch = (*w)->add_channel("/a", "json", 0);
    REQUIRE(ch.ok());
    REQUIRE((*w)->add_attachment("scenario.yaml", "application/yaml", 5, std::vector<std::uint8_t>(yaml.begin(), yaml.end())).ok());
    REQUIRE((*w)->write(*ch, 10, 10, payload(*ch, 0, 20)).ok());
    REQUIRE((*w)->add_attachment("map.bin", "application/octet-stream", 20, binary).ok());
    REQUIRE((*w)->add_attachment("empty", "text/plain", 30, {}).ok());
    REQUIRE((*w)->add_metadata("flockxr", {{"session", "paper"}, {"seed", "7"}}).ok());
    REQUIRE((*w)->add_metadata("empty", {}).ok());
    REQUIRE((*w)->close().ok());
  }
  auto reader = open_reader(path);
  auto attachments = reader->attachments();
  REQUIRE(attachments.ok());
  REQUIRE(attachments->size() == 3);
  CHECK((*attachments)[0].name == "scenario.yaml");
  CHECK((*attachments)[0].media_type == "application/yaml");
  CHECK((*attachments)[0].log_time_ns == 5);
  CHECK(std::string((*attachments)[0].data.begin(), (*attachments)[0].data.end()) == yaml);
  CHECK((*attachments)[1].data == binary);
  CHECK((*attachments)[2].data.empty());
  auto metadata = reader->metadata();
  REQUIRE(metadata.ok());
  REQUIRE(metadata->size() == 2);
  CHECK((*metadata)[0] == MetadataInfo{"flockxr", {{"session", "paper"}, {"seed", "7"}}});
  CHECK((*metadata)[1] == MetadataInfo{"empty", {}});
  CHECK(reader->statistics().attachment_count == 3);
  CHECK(reader->statistics().metadata_count == 2);
}

TEST_CASE("the statistics count messages per channel, schemas, channels, chunks, and span the log times") {
  ScratchDir dir;
  const std::string path = dir.path("stats.mcap");
  std::vector<Sent> sent;
  {
    WriterOptions options;
    options.chunk_size_bytes = 8 << 10;
    auto w = Writer::open(path, options);
    REQUIRE(w.ok());
    sent = write_recording(**w, 2.0, 3'000'000);
    const auto unused = (*w)->add_channel("/unused", "json", 0);
    REQUIRE(unused.ok());
    REQUIRE((*w)->close().ok());
  }
  auto reader = open_reader(path);
  const Statistics& s = reader->statistics();
  CHECK(s.message_count == sent.size());
  CHECK(s.schema_count == 2);
  CHECK(s.channel_count == 4);
  CHECK(s.chunk_count == reader->chunk_indexes().size());
  std::map<std::uint16_t, std::uint64_t> counts;
  std::uint64_t lo = ~std::uint64_t{0}, hi = 0;
  for (const auto& m : sent) {
    ++counts[m.channel];
    lo = std::min(lo, m.log_ns);
    hi = std::max(hi, m.log_ns);
  }
  counts[*reader->channel_by_topic("/unused")] = 0;
  CHECK(s.channel_message_counts == counts);
  CHECK(s.message_start_time_ns == lo);
  CHECK(s.message_end_time_ns == hi);
}

TEST_CASE("log times that go back a little: chunk start and end are min and max, message indexes sorted, reads in order") {
  ScratchDir dir;
  const std::string path = dir.path("jitter.mcap");
  std::vector<Sent> sent;
  {
    WriterOptions options;
    options.chunk_size_bytes = 4 << 10;
    auto w = Writer::open(path, options);
    REQUIRE(w.ok());
    sent = write_recording(**w, 3.0, 25'000'000);  // up to 25 ms back: beyond the 10 ms tick
    REQUIRE((*w)->close().ok());
  }
  bool out_of_order = false;
  for (std::size_t i = 1; i < sent.size(); ++i) out_of_order |= sent[i].log_ns < sent[i - 1].log_ns;
  REQUIRE(out_of_order);

  auto reader = open_reader(path);
  check_all_messages(*reader, sent);

  // Each chunk's start/end are the min/max of the messages it holds.
  std::vector<std::uint64_t> lo(reader->chunk_indexes().size(), ~std::uint64_t{0}), hi(lo.size(), 0);
  for (const auto& [id, channel] : reader->channels()) {
    for (const auto& ref : reader->index(id)) {
      lo[ref.chunk] = std::min(lo[ref.chunk], ref.log_time_ns);
      hi[ref.chunk] = std::max(hi[ref.chunk], ref.log_time_ns);
    }
  }
  for (std::size_t i = 0; i < lo.size(); ++i) {
    CHECK(reader->chunk_indexes()[i].message_start_time_ns == lo[i]);
    CHECK(reader->chunk_indexes()[i].message_end_time_ns == hi[i]);
  }

  // The Message Index records in the file are sorted by log time (the spec's wish).
  const auto file = flockxr::mcap::test::read_file(path);
  for (const auto& ci : reader->chunk_indexes()) {
    std::size_t pos = ci.chunk_start_offset + ci.chunk_length;
    const std::size_t end = pos + ci.message_index_length;
    while (pos < end) {
      auto rec = next_record(std::span(file).first(end), &pos);
      REQUIRE(rec.ok());
      REQUIRE(rec.value().has_value());
      auto mi = decode_message_index(rec.value()->content);
      REQUIRE(mi.ok());
      CHECK(std::is_sorted(mi->records.begin(), mi->records.end(),
                           [](const auto& a, const auto& b) { return a.first < b.first; }));
      CHECK(ci.message_index_offsets.contains(mi->channel_id));
    }
  }

  // read_messages yields log-time order over all channels.
  std::uint64_t previous = 0;
  std::size_t n = 0;
  REQUIRE(reader->read_messages(0, ~std::uint64_t{0}, [&](const Message& m) {
    CHECK(m.log_time_ns >= previous);
    previous = m.log_time_ns;
    ++n;
    return true;
  }).ok());
  CHECK(n == sent.size());
}

TEST_CASE("flush hands the open chunk to the OS, schemas and channels are in the file at once") {
  ScratchDir dir;
  const std::string path = dir.path("flush.mcap");
  auto w = Writer::open(path, {});
  REQUIRE(w.ok());
  const std::uint64_t after_header = (*w)->bytes_written();
  CHECK(after_header == std::filesystem::file_size(path));
  const auto s = (*w)->add_schema("S", "jsonschema", std::vector<std::uint8_t>{'{', '}'});
  REQUIRE(s.ok());
  const auto ch = (*w)->add_channel("/a", "json", *s);
  REQUIRE(ch.ok());
  CHECK((*w)->bytes_written() > after_header);
  CHECK((*w)->bytes_written() == std::filesystem::file_size(path));
  for (int i = 0; i < 10; ++i) REQUIRE((*w)->write(*ch, 100 + static_cast<std::uint64_t>(i), 100, payload(*ch, 1, 50)).ok());
  const std::uint64_t before = (*w)->bytes_written();
  CHECK((*w)->buffered_bytes() == 10 * (kRecordPrefixBytes + 22 + 50));
  REQUIRE((*w)->flush().ok());
  CHECK((*w)->buffered_bytes() == 0);
  CHECK((*w)->bytes_written() > before);
  CHECK((*w)->bytes_written() == std::filesystem::file_size(path));
  REQUIRE((*w)->flush().ok());  // nothing open: nothing written
  CHECK((*w)->bytes_written() == std::filesystem::file_size(path));
}

TEST_CASE("the writer checks its arguments without giving up, dedupes identical schemas and channels, refuses after close") {
  ScratchDir dir;
  const std::string path = dir.path("args.mcap");
  auto w = Writer::open(path, {});
  REQUIRE(w.ok());
  const std::vector<std::uint8_t> data = {1, 2};
  const auto a = (*w)->add_schema("A", "flatbuffer", data);
  const auto again = (*w)->add_schema("A", "flatbuffer", data);
  const auto b = (*w)->add_schema("A", "flatbuffer", std::vector<std::uint8_t>{1, 3});
  REQUIRE(a.ok());
  REQUIRE(again.ok());
  REQUIRE(b.ok());
  CHECK(*a == 1);
  CHECK(*again == 1);
  CHECK(*b == 2);
  auto unknown_schema = (*w)->add_channel("/x", "flatbuffer", 9);
  REQUIRE(!unknown_schema.ok());
  CHECK(unknown_schema.error().kind == ErrorKind::kInvalidInput);
  const auto ch = (*w)->add_channel("/x", "flatbuffer", *a);
  const auto ch_again = (*w)->add_channel("/x", "flatbuffer", *a);
  REQUIRE(ch.ok());
  REQUIRE(ch_again.ok());
  CHECK(*ch == *ch_again);
  auto unknown_channel = (*w)->write(77, 1, 1, data);
  REQUIRE(!unknown_channel.ok());
  CHECK(unknown_channel.error().reason.find("channel 77") != std::string::npos);
  REQUIRE((*w)->write(*ch, 1, 1, data).ok());  // still usable
  REQUIRE((*w)->close().ok());
  CHECK((*w)->close().ok());
  auto after = (*w)->write(*ch, 2, 2, data);
  REQUIRE(!after.ok());
  CHECK(after.error().kind == ErrorKind::kRefused);
  auto reader = open_reader(path);
  CHECK(reader->statistics().message_count == 1);
  CHECK(reader->schemas().size() == 2);
  CHECK(reader->channels().size() == 1);
}

TEST_CASE("an empty recording (no messages) is a valid indexed file, and the destructor closes an open writer") {
  ScratchDir dir;
  {
    auto w = Writer::open(dir.path("empty.mcap"), {});
    REQUIRE(w.ok());
    REQUIRE((*w)->close().ok());
  }
  auto empty = open_reader(dir.path("empty.mcap"));
  CHECK(empty->statistics().message_count == 0);
  CHECK(empty->chunk_indexes().empty());
  {
    auto w = Writer::open(dir.path("dtor.mcap"), {});
    REQUIRE(w.ok());
    const auto ch = (*w)->add_channel("/a", "json", 0);
    REQUIRE(ch.ok());
    REQUIRE((*w)->write(*ch, 5, 5, payload(1, 1, 10)).ok());
  }  // no close(): the destructor closes it
  auto closed = open_reader(dir.path("dtor.mcap"));
  CHECK(closed->statistics().message_count == 1);
}

TEST_CASE("a reader reads a file whose chunks carry no message indexes (another writer's choice) by scanning the chunks") {
  // Built from the record layer: Header, Channel, two chunks without Message Index records,
  // and a summary whose Chunk Indexes have empty message_index_offsets.
  ScratchDir dir;
  const std::string path = dir.path("unindexed-chunks.mcap");
  std::vector<std::uint8_t> file(kMagic.begin(), kMagic.end());
  encode_header(file, Header{"", "other"});
  const ChannelInfo channel{5, 0, "/a", "json", {}};
  encode_channel(file, channel);
  SummaryBuilder summary;
  summary.add_channel(channel);
  Compressor compressor;
  for (int c = 0; c < 2; ++c) {
    ChunkBuilder chunk;
    for (int i = 0; i < 3; ++i) {
      const std::uint64_t t = static_cast<std::uint64_t>(100 * c + 30 - 10 * i);  // backwards inside a chunk
      chunk.add_message(5, static_cast<std::uint32_t>(3 * c + i), t, t, payload(5, t, 8));
    }
    auto finished = chunk.finish(Compression::kLz4, compressor, file.size());
    REQUIRE(finished.ok());
    ChunkIndex ci = finished->index;
    // Keep only the Chunk record: drop its Message Index records.
    file.insert(file.end(), finished->bytes.begin(), finished->bytes.begin() + static_cast<std::ptrdiff_t>(ci.chunk_length));
    ci.message_index_offsets.clear();
    ci.message_index_length = 0;
    summary.add_chunk(ci, finished->messages_per_channel);
  }
  const auto tail = summary.encode_tail(file.size(), 0);
  file.insert(file.end(), tail.begin(), tail.end());
  flockxr::mcap::test::write_file(path, file);

  auto reader = open_reader(path);
  const auto& index = reader->index(5);
  REQUIRE(index.size() == 6);
  const std::vector<std::uint64_t> times = {10, 20, 30, 110, 120, 130};
  for (std::size_t i = 0; i < index.size(); ++i) {
    CHECK(index[i].log_time_ns == times[i]);
    auto m = reader->read(index[i]);
    REQUIRE(m.ok());
    CHECK(m->data == payload(5, times[i], 8));
  }
}
