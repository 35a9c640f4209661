#include "dds/cdr.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/ddsi_serdata.h>

#include <cstring>

namespace flockxr::dds {
namespace {

constexpr std::uint32_t kXcdr1 = 1;  // CDR_ENC_VERSION_1
constexpr std::size_t kHeader = 4;

/// An output stream that frees its buffer.
struct OutStream {
  OutStream() { dds_ostreamLE_init(&os, 0, kXcdr1); }
  ~OutStream() { dds_ostreamLE_fini(&os); }
  OutStream(const OutStream&) = delete;
  OutStream& operator=(const OutStream&) = delete;
  dds_ostreamLE_t os;
};

}  // namespace

std::vector<std::uint8_t> cdr_bytes(const ddsi_serdata& serdata) {
  std::vector<std::uint8_t> bytes(ddsi_serdata_size(&serdata));
  ddsi_serdata_to_ser(&serdata, 0, bytes.size(), bytes.data());
  return bytes;
}

Result<std::vector<std::uint8_t>> serialize_cdr(const dds_topic_descriptor_t& type, const void* sample) {
  OutStream out;
  if (dds_stream_writeLE(&out.os, static_cast<const char*>(sample), type.m_ops) == nullptr)
    return invalid_input(std::string("Cyclone cannot serialize this ") + type.m_typename + " sample");
  const std::uint32_t body = out.os.x.m_index;
  const std::uint32_t pad = (4 - body % 4) % 4;
  std::vector<std::uint8_t> bytes(kHeader + body + pad, 0);
  bytes[0] = kCdrLittleEndian[0];
  bytes[1] = kCdrLittleEndian[1];
  bytes[3] = static_cast<std::uint8_t>(pad);  // options, big endian: the padding's length
  if (body > 0) std::memcpy(bytes.data() + kHeader, out.os.x.m_buffer, body);
  return bytes;
}

Result<void> deserialize_cdr(const dds_topic_descriptor_t& type, std::span<const std::uint8_t> cdr, void* sample) {
  if (cdr.size() < kHeader) return invalid_input("a CDR sample of " + std::to_string(cdr.size()) + " bytes has no header");
  if (cdr[0] != 0x00 || cdr[1] > 0x01)
    return invalid_input("not XCDR1 (encapsulation " + std::to_string(cdr[0]) + ", " + std::to_string(cdr[1]) + ")");
  const bool swap = cdr[1] != kCdrLittleEndian[1];  // big endian on this little-endian host
  // Normalizing swaps in place (and checks): a copy of the body.
  std::vector<char> body(cdr.begin() + kHeader, cdr.end());
  const auto size = static_cast<std::uint32_t>(body.size());
  std::uint32_t used = 0;
  if (dds_stream_normalize_data(body.data(), &used, size, swap, kXcdr1, type.m_ops) == nullptr)
    return invalid_input(std::string("not a valid ") + type.m_typename + " sample");
  dds_istream_t is;
  dds_istream_init(&is, used, body.data(), kXcdr1);
  dds_stream_read(&is, static_cast<char*>(sample), type.m_ops);
  dds_istream_fini(&is);
  return {};
}

}  // namespace flockxr::dds
