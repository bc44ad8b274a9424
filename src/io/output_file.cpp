#include "allmin/io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace allmin {
namespace {

namespace fs = std::filesystem;

// Large enough that a results row never goes through write(2) alone, small enough to stay in
// cache.
constexpr std::size_t kBufferSize = 64 * 1024;

// The whole of [data, data + size) to fd, across partial writes and signals; errno on failure.
bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw OutputError("(output)", "cannot write a file with an empty name");
  std::error_code ec;
  fs::path target(path_);
  // A link is followed: the file it names is replaced, the link stays.
  if (fs::is_symlink(fs::symlink_status(target, ec))) {
    const fs::path resolved = fs::weakly_canonical(target, ec);
    if (!ec) target = resolved;
  }
  target_ = target.string();
  struct stat info {};
  in_place_ = ::stat(target_.c_str(), &info) == 0 && !S_ISREG(info.st_mode);
  if (in_place_ && S_ISDIR(info.st_mode)) fail("is a directory", 0);
  if (in_place_) {
    temporary_ = target_;
    fd_ = ::open(target_.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  } else {
    // Appends, not operator+ chains (GCC 12 warns falsely, -Wrestrict, on some).
    std::string name = ".";
    name.append(target.filename().string()).append(".tmp-").append(std::to_string(::getpid()));
    temporary_ = (target.parent_path() / name).string();
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  }
  if (fd_ < 0) fail("cannot write", errno);
  buffer_.reserve(kBufferSize);
}

OutputFile::~OutputFile() {
  discard();
}

void OutputFile::fail(const char* what, int error) {
  discard();
  std::string message = what;
  if (error != 0) message.append(": ").append(std::strerror(error));
  throw OutputError(path_, message);
}

void OutputFile::flush() {
  if (!write_all(fd_, buffer_.data(), buffer_.size())) fail("cannot write", errno);
  buffer_.clear();
}

void OutputFile::write(std::string_view text) {
  if (fd_ < 0) fail("cannot write: the file is closed", 0);
  if (buffer_.size() + text.size() > kBufferSize) {
    flush();
    if (text.size() > kBufferSize) {
      if (!write_all(fd_, text.data(), text.size())) fail("cannot write", errno);
      return;
    }
  }
  buffer_.append(text);  // within the reserved capacity: no allocation
}

void OutputFile::commit() {
  if (fd_ < 0) fail("cannot write: the file is closed", 0);
  flush();
  const int fd = fd_;
  fd_ = -1;
  // close reports delayed write errors (network file systems, quotas).
  if (::close(fd) != 0) {
    const int error = errno;
    if (!in_place_) ::unlink(temporary_.c_str());
    fail("cannot write", error);
  }
  if (!in_place_ && std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary_.c_str());
    fail("cannot write (renaming its temporary file)", error);
  }
  committed_ = true;
}

void OutputFile::discard() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
    if (!in_place_ && !committed_) ::unlink(temporary_.c_str());
  }
}

void write_file(const std::string& path, std::string_view text) {
  OutputFile file(path);
  file.write(text);
  file.commit();
}

}  // namespace allmin
