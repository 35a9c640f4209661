#pragma once

// The two kinds of file access MCAP needs, over POSIX descriptors: an append-only output that
// hands every append to the OS at once (write(2), so a kill -9 keeps it) and remembers its
// first error, and a random-access input (pread) that checks every range against the size.

#include "common/core/result.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace flockxr::mcap {

/// An append-only file. After the first failed append every later call returns that Error.
class OutputFile {
 public:
  /// Creates or truncates `path` (mode 0644).
  static Result<OutputFile> create(const std::string& path);
  /// No file (is_open() false).
  OutputFile() = default;
  /// Takes over `other`'s descriptor and state.
  OutputFile(OutputFile&& other) noexcept;
  /// Closes this descriptor (if open), then takes over `other`'s.
  OutputFile& operator=(OutputFile&& other) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  /// Closes the descriptor if still open (errors ignored: call close() to see them).
  ~OutputFile();

  /// Writes all of `bytes` at the end of the file (write(2) until done). On failure (ENOSPC,
  /// EIO...) cuts the file back to its size before this call, so that it ends on a whole
  /// record, and returns "<path>: <strerror>"; that Error is then sticky.
  Result<void> append(std::span<const std::uint8_t> bytes);
  /// Closes the descriptor (close(2)'s error is reported: NFS and some disks report ENOSPC there).
  Result<void> close();

  /// Bytes in the file so far [bytes].
  std::uint64_t size() const { return size_; }
  /// CRC32 of every byte appended so far.
  std::uint32_t crc() const { return crc_; }
  /// The sticky error, if an append or close failed.
  const Error* error() const { return failed_ ? &error_ : nullptr; }
  /// The file's path as given.
  const std::string& path() const { return path_; }
  /// True while the descriptor is open.
  bool is_open() const { return fd_ >= 0; }

 private:
  Error fail(const std::string& what, int err);
  int fd_ = -1;
  std::string path_;
  std::uint64_t size_ = 0;
  std::uint32_t crc_ = 0;
  bool failed_ = false;
  Error error_;
};

/// A file read at offsets (pread); its size is taken once at open.
class InputFile {
 public:
  /// Opens `path` read-only.
  static Result<InputFile> open(const std::string& path);
  /// No file (every read fails).
  InputFile() = default;
  /// Takes over `other`'s descriptor.
  InputFile(InputFile&& other) noexcept;
  /// Closes this descriptor (if open), then takes over `other`'s.
  InputFile& operator=(InputFile&& other) noexcept;
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  /// Closes the descriptor.
  ~InputFile();

  /// `length` bytes from `offset` [bytes]; an Error when the range is not inside the file.
  Result<std::vector<std::uint8_t>> read(std::uint64_t offset, std::uint64_t length) const;
  /// Reads `out.size()` bytes from `offset` into `out`; an Error when the range is not inside the file.
  Result<void> read_into(std::uint64_t offset, std::span<std::uint8_t> out) const;
  /// The file's size at open [bytes].
  std::uint64_t size() const { return size_; }
  /// The file's path as given.
  const std::string& path() const { return path_; }

 private:
  int fd_ = -1;
  std::string path_;
  std::uint64_t size_ = 0;
};

}  // namespace flockxr::mcap
