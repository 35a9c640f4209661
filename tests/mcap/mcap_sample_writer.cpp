// mcap_sample_writer <dir>: writes sample MCAP files for the reference readers
// (mcap_reference_test.mjs) and what they must find in them:
//   zstd.mcap, lz4.mcap, none.mcap  the same recording with each chunk compression: three schemas,
//                                   four channels (one without schema), ~900 messages with log
//                                   times that go back a little, attachments, metadata
//   torn.mcap                       zstd.mcap cut inside its last chunk (as after kill -9)
//   recovered.mcap                  recover(torn.mcap)
//   expected.json                   everything written, and what the torn file still holds

#include "mcap/reader.hpp"
#include "mcap/recover.hpp"
#include "mcap/writer.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <tuple>
#include <string>
#include <vector>

namespace mcap = flockxr::mcap;

namespace {

struct Sent {
  std::uint16_t channel;
  std::uint32_t sequence;
  std::uint64_t log_ns, publish_ns;
  std::vector<std::uint8_t> data;
};

std::string hex(const std::vector<std::uint8_t>& b) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  s.reserve(b.size() * 2);
  for (auto v : b) {
    s.push_back(digits[v >> 4]);
    s.push_back(digits[v & 15]);
  }
  return s;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string json_map(const std::map<std::string, std::string>& m) {
  std::string out = "{";
  for (const auto& [k, v] : m) {
    if (out.size() > 1) out += ',';
    out += quote(k);
    out += ':';
    out += quote(v);
  }
  return out + "}";
}

std::vector<std::uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }

std::vector<std::uint8_t> pattern(std::uint64_t seed, std::size_t n) {
  std::vector<std::uint8_t> out(n);
  std::mt19937_64 rng(seed);
  for (std::size_t i = 0; i < n; ++i) out[i] = i % 3 == 0 ? static_cast<std::uint8_t>(rng()) : static_cast<std::uint8_t>(i);
  return out;
}

int fail(const std::string& what, const flockxr::Error& e) {
  std::cerr << "mcap_sample_writer: " << what << ": " << e.reason << "\n";
  return 1;
}

const std::vector<std::pair<std::string, std::vector<std::uint8_t>>> kAttachments = {
    {"scenario.yaml", bytes("name: sample\ndrones: 3\n")},
    {"calibration.bin", pattern(77, 5000)},
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: mcap_sample_writer <output directory>\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);

  const std::vector<std::uint8_t> bfbs = pattern(1, 64);  // stands in for a .bfbs
  const std::vector<std::uint8_t> point = bytes("float64 x\nfloat64 y\nfloat64 z\n");
  const std::vector<std::uint8_t> jsonschema = bytes("{\"type\":\"object\"}");
  const std::map<std::string, std::string> qos = {{"offered_qos_profiles", ""}, {"note", "cdr \"quoted\""}};
  const std::vector<std::pair<std::string, std::map<std::string, std::string>>> metadata = {
      {"flockxr", {{"session", "sample"}, {"seed", "7"}}}, {"empty", {}}};

  std::vector<Sent> sent;
  std::map<std::string, std::size_t> chunks_per_file;
  for (const auto& [name, compression] :
       std::vector<std::pair<std::string, mcap::Compression>>{
           {"zstd", mcap::Compression::kZstd}, {"lz4", mcap::Compression::kLz4}, {"none", mcap::Compression::kNone}}) {
    mcap::WriterOptions options;
    options.profile = "";
    options.library = "flockxr-sample";
    options.compression = compression;
    options.chunk_size_bytes = 6000;
    options.chunk_max_duration_ns = 500'000'000;
    const std::string path = (dir / (name + ".mcap")).string();
    auto w = mcap::Writer::open(path, options);
    if (!w) return fail(path, w.error());
    auto s1 = (*w)->add_schema("flockxr.TeamState", "flatbuffer", bfbs);
    auto s2 = (*w)->add_schema("geometry_msgs/msg/Point", "ros2msg", point);
    auto s3 = (*w)->add_schema("Event", "jsonschema", jsonschema);
    if (!s1 || !s2 || !s3) return fail(path, (!s1 ? s1.error() : !s2 ? s2.error() : s3.error()));
    auto c1 = (*w)->add_channel("/team/state", "flatbuffer", *s1);
    auto c2 = (*w)->add_channel("/drone/0/position", "cdr", *s2, qos);
    auto c3 = (*w)->add_channel("/events", "json", *s3);
    auto c4 = (*w)->add_channel("/raw", "application/octet-stream", 0);
    if (!c1 || !c2 || !c3 || !c4) return fail(path, !c1 ? c1.error() : !c2 ? c2.error() : !c3 ? c3.error() : c4.error());
    if (auto r = (*w)->add_attachment(kAttachments[0].first, "application/yaml", 1'000, kAttachments[0].second); !r) {
      return fail(path, r.error());
    }

    sent.clear();
    std::map<std::uint16_t, std::uint32_t> seq;
    std::mt19937_64 jitter(5);
    const std::uint64_t t0 = 1'760'000'000'000'000'000ULL;  // unix time [ns]
    auto send = [&](std::uint16_t ch, std::uint64_t t, std::vector<std::uint8_t> data) -> flockxr::Result<void> {
      const std::uint64_t log = t0 + t - jitter() % 15'000'000;  // up to 15 ms back
      Sent s{ch, seq[ch]++, log, log - 2'000'000, std::move(data)};
      auto r = (*w)->write(s.channel, s.log_ns, s.publish_ns, s.data);
      if (r) sent.push_back(std::move(s));
      return r;
    };
    for (std::uint64_t tick = 0; tick < 600; ++tick) {  // 6 s at 100 Hz
      const std::uint64_t t = 20'000'000 + tick * 10'000'000;
      // CDR: encapsulation header (little-endian XCDR1), then three doubles.
      std::vector<std::uint8_t> cdr = {0x00, 0x01, 0x00, 0x00};
      for (int k = 0; k < 3; ++k) {
        const double v = static_cast<double>(tick) * 0.01 + k;
        std::uint8_t raw[8];
        std::memcpy(raw, &v, 8);
        cdr.insert(cdr.end(), raw, raw + 8);
      }
      if (auto r = send(*c2, t, cdr); !r) return fail(path, r.error());
      if (tick % 2 == 0) {
        if (auto r = send(*c1, t, pattern(tick, 150 + tick % 50)); !r) return fail(path, r.error());
      }
      if (tick % 40 == 0) {
        if (auto r = send(*c3, t, bytes("{\"tick\":" + std::to_string(tick) + ",\"text\":\"h\\u00e9\"}")); !r) {
          return fail(path, r.error());
        }
      }
      if (tick % 100 == 7) {
        if (auto r = send(*c4, t, pattern(1000 + tick, tick % 200 == 7 ? 0 : 3000)); !r) return fail(path, r.error());
      }
      if (tick == 300) {
        if (auto r = (*w)->add_attachment(kAttachments[1].first, "application/octet-stream", t0 + t, kAttachments[1].second); !r) {
          return fail(path, r.error());
        }
      }
      if (tick == 590) {  // before the last chunk closes: in the torn file too
        for (const auto& [mname, entries] : metadata) {
          if (auto r = (*w)->add_metadata(mname, entries); !r) return fail(path, r.error());
        }
      }
    }
    if (auto r = (*w)->close(); !r) return fail(path, r.error());
    auto reader = mcap::Reader::open(path);
    if (!reader) return fail(path, reader.error());
    chunks_per_file[name] = (*reader)->chunk_indexes().size();
  }

  // The torn copy: zstd.mcap cut in the middle of its last chunk.
  const std::string zstd_path = (dir / "zstd.mcap").string();
  auto reader = mcap::Reader::open(zstd_path);
  if (!reader) return fail(zstd_path, reader.error());
  const auto& chunks = (*reader)->chunk_indexes();
  std::size_t last = 0;
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    if (chunks[i].chunk_start_offset > chunks[last].chunk_start_offset) last = i;
  }
  const std::uint64_t cut = chunks[last].chunk_start_offset + chunks[last].chunk_length / 2;
  std::map<std::uint16_t, std::uint64_t> torn_counts;
  for (const auto& [id, c] : (*reader)->channels()) {
    torn_counts[id] = 0;
    for (const auto& ref : (*reader)->index(id)) torn_counts[id] += ref.chunk != last;
  }
  {
    std::ifstream in(zstd_path, std::ios::binary);
    std::vector<char> buf(cut);
    in.read(buf.data(), static_cast<std::streamsize>(cut));
    std::ofstream out(dir / "torn.mcap", std::ios::binary | std::ios::trunc);
    out.write(buf.data(), static_cast<std::streamsize>(cut));
    if (!in || !out) {
      std::cerr << "mcap_sample_writer: cannot write torn.mcap\n";
      return 1;
    }
  }
  auto report = mcap::recover((dir / "torn.mcap").string(), (dir / "recovered.mcap").string());
  if (!report) return fail("recover", report.error());

  std::ostringstream j;
  j << "{\n\"library\":\"flockxr-sample\",\"profile\":\"\",\n\"schemas\":[";
  const std::vector<std::tuple<int, std::string, std::string, std::vector<std::uint8_t>>> schemas = {
      {1, "flockxr.TeamState", "flatbuffer", bfbs}, {2, "geometry_msgs/msg/Point", "ros2msg", point}, {3, "Event", "jsonschema", jsonschema}};
  for (std::size_t i = 0; i < schemas.size(); ++i) {
    const auto& [id, name, encoding, data] = schemas[i];
    j << (i ? "," : "") << "{\"id\":" << id << ",\"name\":" << quote(name) << ",\"encoding\":" << quote(encoding)
      << ",\"data\":\"" << hex(data) << "\"}";
  }
  j << "],\n\"channels\":[";
  for (const auto& [id, c] : (*reader)->channels()) {
    j << (id > 1 ? "," : "") << "{\"id\":" << c.id << ",\"schema_id\":" << c.schema_id << ",\"topic\":" << quote(c.topic)
      << ",\"message_encoding\":" << quote(c.message_encoding) << ",\"metadata\":" << json_map(c.metadata) << "}";
  }
  j << "],\n\"messages\":[\n";
  for (std::size_t i = 0; i < sent.size(); ++i) {
    const auto& s = sent[i];
    j << (i ? ",\n" : "") << "{\"channel\":" << s.channel << ",\"sequence\":" << s.sequence << ",\"log_time\":\"" << s.log_ns
      << "\",\"publish_time\":\"" << s.publish_ns << "\",\"data\":\"" << hex(s.data) << "\"}";
  }
  j << "],\n\"attachments\":[";
  for (std::size_t i = 0; i < kAttachments.size(); ++i) {
    j << (i ? "," : "") << "{\"name\":" << quote(kAttachments[i].first) << ",\"data\":\"" << hex(kAttachments[i].second) << "\"}";
  }
  j << "],\n\"metadata\":[";
  for (std::size_t i = 0; i < metadata.size(); ++i) {
    j << (i ? "," : "") << "{\"name\":" << quote(metadata[i].first) << ",\"entries\":" << json_map(metadata[i].second) << "}";
  }
  j << "],\n\"chunks\":{";
  bool first = true;
  for (const auto& [name, n] : chunks_per_file) {
    j << (first ? "" : ",") << quote(name) << ":" << n;
    first = false;
  }
  j << "},\n\"torn\":{\"complete_chunks\":" << chunks.size() - 1 << ",\"messages_per_channel\":{";
  first = true;
  for (const auto& [id, n] : torn_counts) {
    j << (first ? "" : ",") << "\"" << id << "\":" << n;
    first = false;
  }
  j << "},\"recovered_messages\":" << report->messages << ",\"recovered_chunks\":" << report->chunks << "}\n}\n";
  std::ofstream out(dir / "expected.json", std::ios::trunc);
  out << j.str();
  if (!out) {
    std::cerr << "mcap_sample_writer: cannot write expected.json\n";
    return 1;
  }
  std::cout << "mcap_sample_writer: wrote " << sent.size() << " messages per file, " << chunks_per_file["zstd"]
            << " zstd chunks, torn at byte " << cut << " into " << dir.string() << "\n";
  return 0;
}
