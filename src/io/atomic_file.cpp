#include "bhadyn/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "bhadyn/model/error.hpp"

namespace bhadyn::io {

namespace {
[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw InputError("", what, path.string());
}
[[noreturn]] void fail_write(const std::filesystem::path& path, const std::string& what) {
  throw WriteError("", what, path.string());
}
}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  std::string tmpl = (dir / ("." + path.filename().string() + ".tmpXXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0)
    fail_write(path,
               std::string("cannot create a temporary file next to it: ") + std::strerror(errno));
  const std::string tmp = tmpl;
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string err = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      fail_write(path, "write failed (" + err + "); the existing file is unchanged");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    fail_write(path, "write failed (" + err + "); the existing file is unchanged");
  }
  // Keep the permissions of the file being replaced (mkstemp creates 0600).
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  const auto perms =
      !ec && std::filesystem::exists(status)
          ? status.permissions()
          : std::filesystem::perms::owner_read | std::filesystem::perms::owner_write |
                std::filesystem::perms::group_read | std::filesystem::perms::others_read;
  std::filesystem::permissions(tmp, perms, ec);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    fail_write(path, "cannot replace the file (" + err + "); the existing file is unchanged");
  }
}

AtomicTextFile::AtomicTextFile(std::filesystem::path path) : path_(std::move(path)) {
  const std::filesystem::path dir = path_.has_parent_path() ? path_.parent_path() : ".";
  temporary_ = (dir / ("." + path_.filename().string() + ".tmpXXXXXX")).string();
  fd_ = ::mkstemp(temporary_.data());
  if (fd_ < 0) {
    fail_write(path_,
               std::string("cannot create a temporary file next to it: ") + std::strerror(errno));
  }
}

AtomicTextFile::~AtomicTextFile() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(temporary_.c_str());
  }
}

void AtomicTextFile::write(std::string_view text) {
  buffer_.append(text);
  if (buffer_.size() > (1u << 16)) flush();
}

void AtomicTextFile::flush() {
  std::size_t written = 0;
  while (written < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + written, buffer_.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail_write(path_, std::string("write failed (") + std::strerror(errno) + ")");
    }
    written += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void AtomicTextFile::commit() {
  flush();
  if (::fsync(fd_) != 0 || ::close(fd_) != 0) {
    fd_ = -1;
    ::unlink(temporary_.c_str());
    fail_write(path_, std::string("write failed (") + std::strerror(errno) + ")");
  }
  fd_ = -1;
  ::chmod(temporary_.c_str(), 0644);
  if (::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(temporary_.c_str());
    fail_write(path_, "cannot replace the file (" + err + ")");
  }
}

std::string read_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(path, "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) fail(path, "read failed");
  return ss.str();
}

}  // namespace bhadyn::io
