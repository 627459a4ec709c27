#include "io/output_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "io/manifest.hpp"

namespace gs::io {

namespace fs = std::filesystem;

void fail(const fs::path& file, std::string_view what, int error) {
  throw WriteFailed(fmt::format("{}: {} failed: {}", file.string(), what, std::strerror(error)));
}

OutputFile::OutputFile(fs::path file, Mode mode, fs::path shown)
    : path_(std::move(file)), shown_(shown.empty() ? path_ : std::move(shown)) {
  note_written(path_);
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (mode == Mode::Append ? O_APPEND : O_TRUNC);
  do fd_ = ::open(path_.c_str(), flags, 0644);
  while (fd_ < 0 && errno == EINTR);
  if (fd_ < 0) fail(shown_, "opening the file for writing", errno);
}

OutputFile::OutputFile(OutputFile&& other) noexcept
    : path_(std::move(other.path_)), shown_(std::move(other.shown_)), fd_(std::exchange(other.fd_, -1)) {}

OutputFile& OutputFile::operator=(OutputFile&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    shown_ = std::move(other.shown_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
}

void OutputFile::write(std::span<const std::byte> bytes) {
  if (fd_ < 0) throw std::logic_error(shown_.string() + ": written after it was closed");
  const off_t before = ::lseek(fd_, 0, SEEK_END);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      // The part that went in is cut off again, so that the file ends where the last whole write did.
      if (before >= 0 && ::ftruncate(fd_, before) != 0)
        fail(shown_, "writing (and cutting the part written off again)", error);
      fail(shown_, "writing", error);
    }
    done += static_cast<std::size_t>(n);
  }
}

void OutputFile::sync() {
  if (::fsync(fd_) != 0) fail(shown_, "flushing to the disk", errno);
}

void OutputFile::close() {
  if (fd_ < 0) return;
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0 && errno != EINTR) fail(shown_, "closing", errno);
}

void sync_folder(const fs::path& dir) {
  const fs::path folder = dir.empty() ? fs::path(".") : dir;
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail(folder, "opening the folder", errno);
  const int status = ::fsync(fd), error = errno;
  ::close(fd);
  // Some file systems cannot flush a folder; the rename stands all the same.
  if (status != 0 && error != EINVAL && error != EROFS) fail(folder, "flushing the folder to the disk", error);
}

void rename_file(const fs::path& from, const fs::path& to) {
  note_written(to);
  if (::rename(from.c_str(), to.c_str()) != 0) fail(to, fmt::format("replacing it with {}", from.string()), errno);
  sync_folder(to.parent_path());
}

void replace_file(const fs::path& file, std::span<const std::byte> contents) {
  fs::path temporary = file;
  temporary += ".tmp";
  note_written(file);
  try {
    OutputFile out(temporary, OutputFile::Mode::Truncate, file);
    out.write(contents);
    out.sync();
    out.close();
    rename_file(temporary, file);
  } catch (...) {
    ::unlink(temporary.c_str());
    throw;
  }
}

}  // namespace gs::io
