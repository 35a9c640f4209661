#pragma once

// The link's samples as CDR bytes, as they cross the wire and as rosbag2 stores them (MCAP
// message encoding `cdr`): the 4-byte RTPS encapsulation header, then the XCDR1 body. The
// header is 00 01 (CDR little endian) and two option bytes whose low two bits count the zero
// bytes Cyclone 0.10 pads the sample with to a multiple of 4 (00 00 .. 00 03, as the XTypes
// spec has it); decoders skip both. Only XCDR1 (the link's types are @final, as ROS 2's are).
// Uses Cyclone 0.10's CDR stream functions (dds/ddsi/ddsi_cdrstream.h) with the idlc type
// descriptor's ops: the same serializer and deserializer dds_write and dds_take run.

#include "common/core/result.hpp"

#include <dds/dds.h>

#include <cstdint>
#include <span>
#include <vector>

struct ddsi_serdata;

namespace flockxr::dds {

/// The encapsulation header's first two bytes: XCDR1 little endian (CDR_LE).
inline constexpr std::uint8_t kCdrLittleEndian[2] = {0x00, 0x01};

/// The bytes of a serialized sample Cyclone holds (a serdata of a reader or writer): header
/// and body as they crossed or would cross the wire. One copy, no (de)serialization.
std::vector<std::uint8_t> cdr_bytes(const ddsi_serdata& serdata);

/// `sample` (a C struct of `type`) serialized as a Cyclone 0.10 writer puts it on the wire:
/// header 00 01 00 <pad>, the XCDR1 little-endian body, <pad> zero bytes (to a multiple of
/// 4). Fails (invalid input) when Cyclone's serializer refuses the sample (a bound exceeded).
Result<std::vector<std::uint8_t>> serialize_cdr(const dds_topic_descriptor_t& type, const void* sample);

/// Decodes `cdr` (header and body, either byte order; the host is taken as little endian, as
/// x86-64 and arm64 Linux are) into `sample`, zeroed storage of type.m_size bytes, with
/// Cyclone's own validation (dds_stream_normalize_data: sizes, strings, booleans, bounds) and
/// deserializer. On success the caller frees what it holds with dds_sample_free(sample,
/// &type, DDS_FREE_CONTENTS); on failure it holds nothing.
Result<void> deserialize_cdr(const dds_topic_descriptor_t& type, std::span<const std::uint8_t> cdr, void* sample);

}  // namespace flockxr::dds
