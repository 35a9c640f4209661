#pragma once

// Serialized DDS samples (CDR, as on the wire) to idlc's C structs and back, through the
// same Cyclone DDS 0.10 routines that a reader runs on every sample it receives: the
// encapsulation header picks the byte order and the XCDR version, dds_stream_normalize_data
// validates (lengths, bounds, booleans) and byte-swaps in place, dds_stream_read fills the
// struct. For the fuzz targets and their seed writer only.

#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace flockxr::fuzz {

/// A zeroed, suitably aligned C struct of a topic type that frees what it owns.
class CdrSample {
 public:
  explicit CdrSample(const dds_topic_descriptor_t& type)
      : type_(type), storage_((type.m_size + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t)) {}
  ~CdrSample() { dds_stream_free_sample(get(), type_.m_ops); }
  CdrSample(const CdrSample&) = delete;
  CdrSample& operator=(const CdrSample&) = delete;

  void* get() { return storage_.data(); }
  template <typename T>
  const T& as() const { return *reinterpret_cast<const T*>(storage_.data()); }

  /// Reads `cdr` (4-byte encapsulation header, then the body); false where Cyclone refuses
  /// the sample: an unknown or non-plain encoding, padding longer than the body, a body that
  /// fails normalization. XCDR2 only with `xcdr2`: Cyclone 0.10.2's normalization misjudges
  /// 64-bit arrays in XCDR2 (fixed upstream after 0.10.2, eclipse-cyclonedds PR #1559), and
  /// dds_stream_read then reads past the sample; docs/RELIABILITY.md.
  bool read(std::span<const std::uint8_t> cdr, bool xcdr2) {
    if (cdr.size() < 4) return false;
    const unsigned identifier = (unsigned{cdr[0]} << 8) | cdr[1];
    const unsigned options = (unsigned{cdr[2]} << 8) | cdr[3];
    // Plain CDR only (the link's types are @final): 0x0000/0x0001 XCDR1, 0x0006/0x0007 XCDR2.
    std::uint32_t xcdr_version = 0;
    if (identifier == 0x0000 || identifier == 0x0001) xcdr_version = 1;
    else if (xcdr2 && (identifier == 0x0006 || identifier == 0x0007)) xcdr_version = 2;
    else return false;
    const bool little_endian = (identifier & 1u) != 0;
    const std::size_t padding = options & 3u;
    if (cdr.size() - 4 < padding) return false;
    body_.assign(cdr.begin() + 4, cdr.end() - static_cast<std::ptrdiff_t>(padding));
    body_.reserve(1);  // never a null pointer, even for an empty body
    const auto size = static_cast<std::uint32_t>(body_.size());
    std::uint32_t offset = 0;
    const bool swap = little_endian != (DDSRT_ENDIAN == DDSRT_LITTLE_ENDIAN);
    if (dds_stream_normalize_data(reinterpret_cast<char*>(body_.data()), &offset, size, swap, xcdr_version, type_.m_ops) ==
        nullptr)
      return false;
    dds_istream_t in;
    dds_istream_init(&in, offset, body_.data(), xcdr_version);
    dds_stream_read(&in, static_cast<char*>(get()), type_.m_ops);
    dds_istream_fini(&in);
    return true;
  }

 private:
  const dds_topic_descriptor_t& type_;
  std::vector<std::max_align_t> storage_;
  std::vector<std::uint8_t> body_;
};

/// `sample` (a C struct of `type`) as a writer sends it: header CDR_LE (XCDR1), then the body.
inline std::vector<std::uint8_t> write_cdr(const void* sample, const dds_topic_descriptor_t& type) {
  dds_ostream_t out;
  dds_ostream_init(&out, 0, /*xcdr_version=*/1);
  dds_stream_write(&out, static_cast<const char*>(sample), type.m_ops);
  std::vector<std::uint8_t> cdr = {0x00, 0x01, 0x00, 0x00};
  cdr.insert(cdr.end(), out.m_buffer, out.m_buffer + out.m_index);
  dds_ostream_fini(&out);
  return cdr;
}

}  // namespace flockxr::fuzz
