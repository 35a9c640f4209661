#include "mcap/file_io.hpp"

#include "mcap/crc32.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace flockxr::mcap {

namespace {

std::string describe(const std::string& path, const std::string& what, int err) {
  return path + ": " + what + ": " + std::strerror(err);
}

}  // namespace

Result<OutputFile> OutputFile::create(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return io_error(describe(path, "cannot create", errno));
  OutputFile f;
  f.fd_ = fd;
  f.path_ = path;
  return f;
}

OutputFile::OutputFile(OutputFile&& other) noexcept { *this = std::move(other); }

OutputFile& OutputFile::operator=(OutputFile&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    path_ = std::move(other.path_);
    size_ = other.size_;
    crc_ = other.crc_;
    failed_ = other.failed_;
    error_ = std::move(other.error_);
  }
  return *this;
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
}

Error OutputFile::fail(const std::string& what, int err) {
  failed_ = true;
  error_ = io_error(describe(path_, what, err));
  return error_;
}

Result<void> OutputFile::append(std::span<const std::uint8_t> bytes) {
  if (failed_) return error_;
  if (fd_ < 0) return io_error(path_ + ": the file is closed");
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;  // write(2) returning 0 for a non-empty buffer: treat as full
      const Error e = fail("write failed", err);
      // Keep the file on a record boundary: drop the part of this append that reached it.
      if (done > 0 && ::ftruncate(fd_, static_cast<off_t>(size_)) == 0) {
        ::lseek(fd_, static_cast<off_t>(size_), SEEK_SET);
      }
      return e;
    }
    done += static_cast<std::size_t>(n);
  }
  size_ += bytes.size();
  crc_ = crc32_update(crc_, bytes);
  return {};
}

Result<void> OutputFile::close() {
  if (fd_ < 0) return failed_ ? Result<void>(error_) : Result<void>();
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0 && !failed_) return fail("close failed", errno);
  if (failed_) return error_;
  return {};
}

Result<InputFile> InputFile::open(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    return Error{err == ENOENT ? ErrorKind::kNotFound : ErrorKind::kIo, describe(path, "cannot open", err)};
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    return io_error(describe(path, "cannot stat", err));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return invalid_input(path + ": not a regular file");
  }
  InputFile f;
  f.fd_ = fd;
  f.path_ = path;
  f.size_ = static_cast<std::uint64_t>(st.st_size);
  return f;
}

InputFile::InputFile(InputFile&& other) noexcept { *this = std::move(other); }

InputFile& InputFile::operator=(InputFile&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    path_ = std::move(other.path_);
    size_ = other.size_;
  }
  return *this;
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

Result<std::vector<std::uint8_t>> InputFile::read(std::uint64_t offset, std::uint64_t length) const {
  if (offset > size_ || length > size_ - offset) {
    return invalid_input(path_ + ": " + std::to_string(length) + " bytes at offset " + std::to_string(offset) +
                         " lie beyond the end of the file (" + std::to_string(size_) + " bytes)");
  }
  std::vector<std::uint8_t> out(static_cast<std::size_t>(length));
  auto r = read_into(offset, out);
  if (!r) return r.error();
  return out;
}

Result<void> InputFile::read_into(std::uint64_t offset, std::span<std::uint8_t> out) const {
  if (offset > size_ || out.size() > size_ - offset) {
    return invalid_input(path_ + ": " + std::to_string(out.size()) + " bytes at offset " + std::to_string(offset) +
                         " lie beyond the end of the file (" + std::to_string(size_) + " bytes)");
  }
  std::size_t done = 0;
  while (done < out.size()) {
    const ssize_t n = ::pread(fd_, out.data() + done, out.size() - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return io_error(describe(path_, "read failed", errno));
    if (n == 0) return io_error(path_ + ": the file shrank while being read");
    done += static_cast<std::size_t>(n);
  }
  return {};
}

}  // namespace flockxr::mcap
