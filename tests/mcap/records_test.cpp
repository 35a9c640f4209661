// MCAP records: the byte layout of the specification, round trips, and decoders that refuse
// truncated or inconsistent content; chunk compression and CRC32.

#include "mcap/byte_io.hpp"
#include "mcap/compression.hpp"
#include "mcap/crc32.hpp"
#include "mcap/records.hpp"

#include <doctest/doctest.h>

#include <functional>
#include <string>
#include <vector>

using namespace flockxr;
using namespace flockxr::mcap;

namespace {

std::vector<std::uint8_t> bytes(std::string_view s) { return {s.begin(), s.end()}; }

/// The content of the single record in `buffer`, checking its opcode and framing.
std::span<const std::uint8_t> only_record(const std::vector<std::uint8_t>& buffer, Opcode op) {
  std::size_t pos = 0;
  auto rec = next_record(buffer, &pos);
  REQUIRE(rec.ok());
  REQUIRE(rec.value().has_value());
  CHECK(rec.value()->opcode == static_cast<std::uint8_t>(op));
  CHECK(pos == buffer.size());
  return rec.value()->content;
}

/// Every strict prefix of `content` must decode to an Error (the fields all have fixed sizes or
/// length prefixes, so a prefix is always short of something).
template <class Decode>
void every_prefix_fails(std::span<const std::uint8_t> content, Decode decode) {
  for (std::size_t n = 0; n < content.size(); ++n) {
    auto r = decode(content.first(n));
    CHECK_MESSAGE(!r.ok(), "a prefix of " << n << " of " << content.size() << " bytes decoded");
  }
}

}  // namespace

TEST_CASE("CRC32 is zlib CRC32 (check value 0xCBF43926 for 123456789) and continues across pieces") {
  const auto data = bytes("123456789");
  CHECK(crc32(data) == 0xCBF43926u);
  CHECK(crc32_update(crc32(std::span(data).first(4)), std::span(data).subspan(4)) == 0xCBF43926u);
  CHECK(crc32({}) == 0u);
}

TEST_CASE("the Header is laid out as the specification says: opcode, uint64 length, two uint32-prefixed strings") {
  std::vector<std::uint8_t> out;
  encode_header(out, Header{"ros2", "x"});
  const std::vector<std::uint8_t> expected = {0x01, 13, 0, 0, 0, 0, 0, 0, 0, 4, 0, 0, 0, 'r', 'o', 's', '2', 1, 0, 0, 0, 'x'};
  CHECK(out == expected);
  auto h = decode_header(only_record(out, Opcode::kHeader));
  REQUIRE(h.ok());
  CHECK(h->profile == "ros2");
  CHECK(h->library == "x");
  every_prefix_fails(only_record(out, Opcode::kHeader), decode_header);
}

TEST_CASE("a Message is channel (2), sequence (4), log time (8), publish time (8), then the payload to the end") {
  std::vector<std::uint8_t> out;
  const auto payload = bytes("abc");
  encode_message(out, 0x0102, 0x03040506, 0x1112131415161718ULL, 7, payload);
  REQUIRE(out.size() == kRecordPrefixBytes + 22 + 3);
  CHECK(out[0] == 0x05);
  CHECK(out[1] == 25);
  CHECK(out[9] == 0x02);   // channel id, little-endian
  CHECK(out[10] == 0x01);
  CHECK(out[11] == 0x06);  // sequence
  CHECK(out[15] == 0x18);  // log time's low byte
  CHECK(out[22] == 0x11);  // log time's high byte
  CHECK(out[23] == 7);     // publish time
  CHECK(out[31] == 'a');
  auto m = decode_message(only_record(out, Opcode::kMessage));
  REQUIRE(m.ok());
  CHECK(m->channel_id == 0x0102);
  CHECK(m->sequence == 0x03040506u);
  CHECK(m->log_time_ns == 0x1112131415161718ULL);
  CHECK(m->publish_time_ns == 7);
  CHECK(std::vector<std::uint8_t>(m->data.begin(), m->data.end()) == payload);
  every_prefix_fails(only_record(out, Opcode::kMessage).first(22), decode_message);
}

TEST_CASE("Schema, Channel, Metadata and the index records round-trip, and every truncation of them is refused") {
  SUBCASE("Schema") {
    std::vector<std::uint8_t> out;
    const SchemaInfo s{7, "geometry_msgs/msg/Point", "ros2msg", bytes("float64 x\nfloat64 y\nfloat64 z\n")};
    encode_schema(out, s);
    auto d = decode_schema(only_record(out, Opcode::kSchema));
    REQUIRE(d.ok());
    CHECK(d.value() == s);
    every_prefix_fails(only_record(out, Opcode::kSchema), decode_schema);
  }
  SUBCASE("Channel with metadata") {
    std::vector<std::uint8_t> out;
    const ChannelInfo c{3, 7, "/drone/0/pose", "cdr", {{"offered_qos_profiles", "- history: keep_last"}, {"k", ""}}};
    encode_channel(out, c);
    auto d = decode_channel(only_record(out, Opcode::kChannel));
    REQUIRE(d.ok());
    CHECK(d.value() == c);
    every_prefix_fails(only_record(out, Opcode::kChannel), decode_channel);
  }
  SUBCASE("Metadata") {
    std::vector<std::uint8_t> out;
    const MetadataInfo m{"flockxr", {{"session", "paper"}, {"seed", "7"}}};
    encode_metadata(out, m);
    auto d = decode_metadata(only_record(out, Opcode::kMetadata));
    REQUIRE(d.ok());
    CHECK(d.value() == m);
    every_prefix_fails(only_record(out, Opcode::kMetadata), decode_metadata);
  }
  SUBCASE("Message Index") {
    std::vector<std::uint8_t> out;
    MessageIndex mi{4, {{10, 0}, {20, 57}, {20, 90}}};
    encode_message_index(out, mi);
    auto d = decode_message_index(only_record(out, Opcode::kMessageIndex));
    REQUIRE(d.ok());
    CHECK(d->channel_id == 4);
    CHECK(d->records == mi.records);
    every_prefix_fails(only_record(out, Opcode::kMessageIndex), decode_message_index);
  }
  SUBCASE("Chunk Index") {
    std::vector<std::uint8_t> out;
    const ChunkIndex ci{100, 200, 1234, 5678, {{1, 7000}, {2, 7100}}, 300, "zstd", 5000, 9000};
    encode_chunk_index(out, ci);
    auto d = decode_chunk_index(only_record(out, Opcode::kChunkIndex));
    REQUIRE(d.ok());
    CHECK(d.value() == ci);
    every_prefix_fails(only_record(out, Opcode::kChunkIndex), decode_chunk_index);
  }
  SUBCASE("Attachment Index, Metadata Index, Statistics, Summary Offset, Footer, Data End") {
    std::vector<std::uint8_t> out;
    const AttachmentIndex ai{10, 20, 30, 40, 50, "scenario.yaml", "application/yaml"};
    encode_attachment_index(out, ai);
    auto a = decode_attachment_index(only_record(out, Opcode::kAttachmentIndex));
    REQUIRE(a.ok());
    CHECK(a.value() == ai);
    every_prefix_fails(only_record(out, Opcode::kAttachmentIndex), decode_attachment_index);

    out.clear();
    const MetadataIndex mi{11, 22, "flockxr"};
    encode_metadata_index(out, mi);
    auto m = decode_metadata_index(only_record(out, Opcode::kMetadataIndex));
    REQUIRE(m.ok());
    CHECK(m.value() == mi);

    out.clear();
    const Statistics st{99, 2, 3, 1, 4, 5, 1000, 2000, {{1, 50}, {2, 49}, {3, 0}}};
    encode_statistics(out, st);
    auto s = decode_statistics(only_record(out, Opcode::kStatistics));
    REQUIRE(s.ok());
    CHECK(s.value() == st);
    every_prefix_fails(only_record(out, Opcode::kStatistics), decode_statistics);

    out.clear();
    encode_summary_offset(out, SummaryOffset{0x08, 123, 456});
    auto so = decode_summary_offset(only_record(out, Opcode::kSummaryOffset));
    REQUIRE(so.ok());
    CHECK(so->group_opcode == 0x08);
    CHECK(so->group_start == 123);
    CHECK(so->group_length == 456);

    out.clear();
    encode_footer(out, Footer{1, 2, 3});
    CHECK(out.size() == kFooterRecordBytes);
    auto f = decode_footer(only_record(out, Opcode::kFooter));
    REQUIRE(f.ok());
    CHECK(f->summary_start == 1);
    CHECK(f->summary_offset_start == 2);
    CHECK(f->summary_crc == 3u);

    out.clear();
    encode_data_end(out, 0xDEADBEEF);
    CHECK(out.size() == kDataEndRecordBytes);
    auto de = decode_data_end(only_record(out, Opcode::kDataEnd));
    REQUIRE(de.ok());
    CHECK(de.value() == 0xDEADBEEFu);
  }
}

TEST_CASE("an Attachment carries the CRC32 of its fields: a flipped byte is refused, a CRC of 0 is not checked") {
  std::vector<std::uint8_t> out;
  const auto data = bytes("mission: survey\n");
  encode_attachment(out, 5, 6, "scenario.yaml", "application/yaml", data);
  std::vector<std::uint8_t> content(out.begin() + kRecordPrefixBytes, out.end());
  const std::uint32_t crc = static_cast<std::uint32_t>(content[content.size() - 4]) |
                            static_cast<std::uint32_t>(content[content.size() - 3]) << 8 |
                            static_cast<std::uint32_t>(content[content.size() - 2]) << 16 |
                            static_cast<std::uint32_t>(content[content.size() - 1]) << 24;
  CHECK(crc == crc32(std::span(content).first(content.size() - 4)));
  auto a = decode_attachment(content);
  REQUIRE(a.ok());
  CHECK(a->name == "scenario.yaml");
  CHECK(a->media_type == "application/yaml");
  CHECK(a->log_time_ns == 5);
  CHECK(a->create_time_ns == 6);
  CHECK(a->data == data);
  every_prefix_fails(content, decode_attachment);

  auto flipped = content;
  flipped[content.size() - 6] ^= 0x20;  // inside the data
  auto bad = decode_attachment(flipped);
  REQUIRE(!bad.ok());
  CHECK(bad.error().reason.find("CRC") != std::string::npos);

  for (std::size_t k = 0; k < 4; ++k) flipped[flipped.size() - 1 - k] = 0;  // CRC 0: not available
  CHECK(decode_attachment(flipped).ok());
}

TEST_CASE("decoders ignore fields added at the end (the specification lets records grow)") {
  std::vector<std::uint8_t> out;
  const ChannelInfo c{1, 0, "/a", "json", {}};
  encode_channel(out, c);
  std::vector<std::uint8_t> content(out.begin() + kRecordPrefixBytes, out.end());
  content.insert(content.end(), {1, 2, 3, 4, 5});
  auto d = decode_channel(content);
  REQUIRE(d.ok());
  CHECK(d.value() == c);
}

TEST_CASE("lengths larger than the record are refused, not allocated") {
  SUBCASE("a string of 4 GiB - 1 in a Schema") {
    std::vector<std::uint8_t> content;
    ByteWriter w(content);
    w.u16(1);
    w.u32(0xFFFFFFFFu);
    w.bytes(bytes("abc"));
    CHECK(!decode_schema(content).ok());
  }
  SUBCASE("a Chunk whose records length is 2^63") {
    std::vector<std::uint8_t> content;
    ByteWriter w(content);
    w.u64(0);
    w.u64(0);
    w.u64(10);
    w.u32(0);
    w.string("");
    w.u64(std::uint64_t{1} << 63);
    CHECK(!decode_chunk(content).ok());
  }
  SUBCASE("a Message Index array that is not a whole number of entries, or longer than the record") {
    std::vector<std::uint8_t> content;
    ByteWriter w(content);
    w.u16(1);
    w.u32(17);
    w.bytes(std::vector<std::uint8_t>(17, 0));
    CHECK(!decode_message_index(content).ok());
    content.clear();
    w.u16(1);
    w.u32(0xFFFFFFF0u);
    CHECK(!decode_message_index(content).ok());
  }
  SUBCASE("an Attachment whose data length is 2^64 - 1") {
    std::vector<std::uint8_t> content;
    ByteWriter w(content);
    w.u64(0);
    w.u64(0);
    w.string("a");
    w.string("b");
    w.u64(~std::uint64_t{0});
    w.u32(0);
    CHECK(!decode_attachment(content).ok());
  }
  SUBCASE("a record whose content length runs past the buffer, and a cut prefix") {
    std::vector<std::uint8_t> buffer = {0x05, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x7F, 1, 2};
    std::size_t pos = 0;
    CHECK(!next_record(buffer, &pos).ok());
    CHECK(pos == 0);
    buffer.resize(5);
    CHECK(!next_record(buffer, &pos).ok());
    pos = buffer.size();
    auto end = next_record(buffer, &pos);
    REQUIRE(end.ok());
    CHECK(!end.value().has_value());
  }
}

TEST_CASE("chunk compression round-trips with zstd, lz4 (frame format) and none, in the libraries' own frame formats") {
  std::vector<std::uint8_t> records;
  for (int i = 0; i < 20000; ++i) records.push_back(static_cast<std::uint8_t>((i * 7) % 251 < 128 ? i % 13 : i % 3));
  Compressor c;
  Decompressor d;
  for (const Compression kind : {Compression::kZstd, Compression::kLz4, Compression::kNone}) {
    CAPTURE(compression_name(kind));
    std::vector<std::uint8_t> packed;
    REQUIRE(c.compress(kind, records, packed).ok());
    if (kind == Compression::kZstd) {
      CHECK(packed.size() < records.size() / 2);
      CHECK(packed[0] == 0x28);  // zstd frame magic 0xFD2FB528, little-endian
      CHECK(packed[3] == 0xFD);
    }
    if (kind == Compression::kLz4) {
      CHECK(packed.size() < records.size() / 2);
      CHECK(packed[0] == 0x04);  // LZ4 frame magic 0x184D2204, little-endian
      CHECK(packed[3] == 0x18);
    }
    auto back = d.decompress(compression_name(kind), packed, records.size());
    REQUIRE(back.ok());
    CHECK(back.value() == records);
    // Twice with the same contexts.
    REQUIRE(c.compress(kind, records, packed).ok());
    auto again = d.decompress(compression_name(kind), packed, records.size());
    REQUIRE(again.ok());
    CHECK(again.value() == records);

    // The size must match exactly, either way.
    CHECK(!d.decompress(compression_name(kind), packed, records.size() - 1).ok());
    CHECK(!d.decompress(compression_name(kind), packed, records.size() + 1).ok());
    // A cut stream is refused.
    CHECK(!d.decompress(compression_name(kind), std::span(packed).first(packed.size() / 2), records.size()).ok());
  }
}

TEST_CASE("decompression refuses garbage, unknown compressions, and sizes over the limit without allocating them") {
  Decompressor d;
  const std::vector<std::uint8_t> garbage(100, 0xAB);
  CHECK(!d.decompress("zstd", garbage, 1000).ok());
  CHECK(!d.decompress("lz4", garbage, 1000).ok());
  auto bz2 = d.decompress("bz2", garbage, 1000);
  REQUIRE(!bz2.ok());
  CHECK(bz2.error().kind == ErrorKind::kUnsupported);
  auto huge = d.decompress("zstd", garbage, kMaxChunkBytes + 1);
  REQUIRE(!huge.ok());
  CHECK(huge.error().kind == ErrorKind::kUnsupported);

  // A real 1 KiB frame that claims (in the chunk) to be 200 MiB: refused after what it really holds.
  Compressor c;
  std::vector<std::uint8_t> small(1024, 7), packed;
  REQUIRE(c.compress(Compression::kLz4, small, packed).ok());
  CHECK(!d.decompress("lz4", packed, std::uint64_t{200} << 20).ok());
  REQUIRE(c.compress(Compression::kZstd, small, packed).ok());
  CHECK(!d.decompress("zstd", packed, std::uint64_t{200} << 20).ok());
}

TEST_CASE("chunk_records checks the uncompressed CRC (0: not checked)") {
  Compressor c;
  Decompressor d;
  std::vector<std::uint8_t> records;
  encode_message(records, 1, 0, 10, 10, bytes("hello"));
  std::vector<std::uint8_t> packed;
  REQUIRE(c.compress(Compression::kZstd, records, packed).ok());
  ChunkView chunk{10, 10, records.size(), crc32(records), "zstd", packed};
  auto ok = chunk_records(chunk, d);
  REQUIRE(ok.ok());
  CHECK(ok.value() == records);
  chunk.uncompressed_crc ^= 1;
  auto bad = chunk_records(chunk, d);
  REQUIRE(!bad.ok());
  CHECK(bad.error().reason.find("CRC") != std::string::npos);
  chunk.uncompressed_crc = 0;
  CHECK(chunk_records(chunk, d).ok());
}
